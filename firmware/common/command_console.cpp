#include "firmware/common/command_console.hpp"

#include <cstring>

#include "firmware/common/integer_printf.hpp"

namespace mitpar::firmware {

void CommandConsole::poll(std::size_t budget) {
    console_.service();
    reader_.poll(
        console_, budget, [this] { return console_.room() >= kReplyRoom; },
        [this](const char* text, std::size_t length) {
            if (length != 0) {
                handler_(context_, text, length);
            }
            report_dropped();
            write(prompt_);
        },
        [this] {
            write("error: line too long\n");
            write(prompt_);
        });
    console_.service();
}

void CommandConsole::report_dropped() {
    const std::uint32_t dropped = console_.dropped();
    if (dropped != reported_dropped_) {
        reported_dropped_ = dropped;
        char text[64];
        const int n =
            format_text(text, sizeof text, "console: %lu characters dropped since start-up\n",
                        static_cast<unsigned long>(dropped));
        if (n > 0) {
            write(text, static_cast<std::size_t>(n));
        }
    }
}

void CommandConsole::write(const char* text) {
    console_.write(text, std::strlen(text));
}

bool CommandConsole::is(const char* line, std::size_t length, const char* word) {
    return std::strlen(word) == length && std::memcmp(line, word, length) == 0;
}

}  // namespace mitpar::firmware

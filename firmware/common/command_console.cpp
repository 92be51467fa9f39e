#include "firmware/common/command_console.hpp"

#include <cstring>

namespace mitpar::firmware {

void CommandConsole::poll(std::size_t budget) {
    reader_.poll(
        console_, budget,
        [this](const char* text, std::size_t length) {
            if (length != 0) {
                handler_(context_, text, length);
            }
            write(prompt_);
        },
        [this] {
            write("error: line too long\n");
            write(prompt_);
        });
}

void CommandConsole::write(const char* text) {
    console_.write(text, std::strlen(text));
}

bool CommandConsole::is(const char* line, std::size_t length, const char* word) {
    return std::strlen(word) == length && std::memcmp(line, word, length) == 0;
}

}  // namespace mitpar::firmware

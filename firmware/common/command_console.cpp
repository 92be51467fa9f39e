#include "firmware/common/command_console.hpp"

#include <cstring>

namespace mitpar::firmware {

void CommandConsole::poll(std::size_t budget) {
    char c = 0;
    for (std::size_t i = 0; i < budget && console_.read_char(c); ++i) {
        switch (reader_.push(c)) {
            case LineReader::Event::kNone:
                break;
            case LineReader::Event::kLine:
                if (reader_.length() != 0) {
                    handler_(context_, reader_.text(), reader_.length());
                }
                write(prompt_);
                break;
            case LineReader::Event::kOverlong:
                write("error: line too long\n");
                write(prompt_);
                break;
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

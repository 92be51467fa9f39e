// A board terminal for the images with a few one-word commands (servo, force_io): reads
// the waiting characters, hands each complete line to the image, and ends every reply
// with the prompt, so a host program drives it as a user at the terminal does. Runs in
// the background loop only. No echo (the terminal does it).
#pragma once

#include <cstddef>

#include "firmware/common/line_reader.hpp"
#include "hal/console.hpp"

namespace mitpar::firmware {

class CommandConsole {
  public:
    // The line without its end; the handler answers through write().
    using Handler = void (*)(void* context, const char* line, std::size_t length);

    CommandConsole(hal::Console& console, const char* prompt, Handler handler, void* context)
        : console_(console), prompt_(prompt), handler_(handler), context_(context) {}

    // The first prompt.
    void begin() { write(prompt_); }
    // Reads up to `budget` characters; answers every line they complete.
    void poll(std::size_t budget = 64);

    void write(const char* text);
    void write(const char* text, std::size_t length) { console_.write(text, length); }

    // Whether `line` (length `length`, no line end) is exactly `word`.
    static bool is(const char* line, std::size_t length, const char* word);

  private:
    hal::Console& console_;
    const char* prompt_;
    Handler handler_;
    void* context_;
    LineReader reader_{};
};

}  // namespace mitpar::firmware

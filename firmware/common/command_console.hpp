// A board terminal for the images with a few one-word commands (servo, force_io): reads
// the waiting characters, hands each complete line to the image, and ends every reply
// with the prompt, so a host program drives it as a user at the terminal does. Runs in
// the background loop only. No echo (the terminal does it).
//
// A reply is written at once, so it must fit the console's transmit queue: poll() drains
// the queue (hal::Console::service) and reads a line only while the queue has
// kReplyRoom free, so no reply is cut short; the rest of the input waits in the
// receiver, as the operator waits for the prompt. Characters the console dropped all the
// same (a reply longer than kReplyRoom) are owned up to after the next reply.
#pragma once

#include <cstddef>
#include <cstdint>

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
    // The most a handler writes for one line, its prompt included (the servo's status
    // text is the longest, firmware/servo/servo_image.hpp).
    static constexpr std::size_t kReplyRoom = 2304;

    // Drains the console, then reads up to `budget` characters and answers every line
    // they complete while the console has kReplyRoom free.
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
    void report_dropped();

    LineReader reader_{};
    std::uint32_t reported_dropped_ = 0;
};

}  // namespace mitpar::firmware

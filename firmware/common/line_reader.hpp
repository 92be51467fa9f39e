// A console line, one character at a time, in a bounded buffer. A line longer than the
// buffer is not cut into pieces that could each look like a command: the rest of it is
// dropped up to its end, and the caller is told once.
#pragma once

#include <cstddef>

#include "hal/console.hpp"

namespace mitpar::firmware {

class LineReader {
  public:
    // A Figure 2.5 row of 7 indices is about 130 characters.
    static constexpr std::size_t kCapacity = 160;

    enum class Event : unsigned char { kNone, kLine, kOverlong };

    // '\n', '\r' or "\r\n" ends a line. kLine: text()/length() hold it until the next push.
    Event push(char c);
    const char* text() const { return buffer_; }
    std::size_t length() const { return length_; }

    // Reads up to `budget` waiting characters from `console`, calling on_line(text, length)
    // for every line they complete and on_overlong() for every line that was too long.
    // Stops early, before reading a character, once can_read() is false (the caller has
    // no room to answer another line yet; the rest waits in the receiver).
    template <typename CanRead, typename OnLine, typename OnOverlong>
    void poll(hal::Console& console, std::size_t budget, CanRead&& can_read, OnLine&& on_line,
              OnOverlong&& on_overlong) {
        char c = 0;
        for (std::size_t i = 0; i < budget && can_read() && console.read_char(c); ++i) {
            switch (push(c)) {
                case Event::kNone:
                    break;
                case Event::kLine:
                    on_line(text(), length());
                    break;
                case Event::kOverlong:
                    on_overlong();
                    break;
            }
        }
    }

  private:
    char buffer_[kCapacity + 1] = {};
    std::size_t length_ = 0;
    bool overlong_ = false;
    bool after_cr_ = false;
    bool delivered_ = false;
};

}  // namespace mitpar::firmware

// The servo's console with its output paced: what the console's answers write is queued
// here and drain() passes a few characters a background pass on to the board's console.
// The board's DUART driver waits on the transmitter for every character
// (board/ironics_iv3201a/duart_console.hpp), so written at once a `status` (about a
// kilobyte, a second at 9600 baud) would hold the servo's background, which reads the
// learner's heartbeat and sends the servo's messages, for that second; paced, a pass waits
// for at most its few characters. Reads pass straight through.
//
// Fixed capacity: a write that does not fit is cut to what fits and the characters left
// out are counted (dropped()); the queue keeps the order of what it took.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/console.hpp"

namespace mitpar::firmware::servo {

class PacedConsole final : public hal::Console {
  public:
    static constexpr std::size_t kCapacity = 4096;

    explicit PacedConsole(hal::Console& console) : console_(console) {}
    PacedConsole(const PacedConsole&) = delete;
    PacedConsole& operator=(const PacedConsole&) = delete;

    void write(const char* text, std::size_t length) override {
        for (std::size_t i = 0; i < length; ++i) {
            if (count_ == kCapacity) {
                dropped_ += static_cast<std::uint32_t>(length - i);
                return;
            }
            queue_[(first_ + count_) % kCapacity] = text[i];
            ++count_;
        }
    }
    bool read_char(char& c) override { return console_.read_char(c); }

    // Passes up to `budget` queued characters on, in one write of the board's console
    // per contiguous run.
    void drain(std::size_t budget) {
        while (budget > 0 && count_ > 0) {
            std::size_t run = kCapacity - first_;
            run = run < count_ ? run : count_;
            run = run < budget ? run : budget;
            console_.write(&queue_[first_], run);
            first_ = (first_ + run) % kCapacity;
            count_ -= run;
            budget -= run;
        }
    }

    std::size_t queued() const { return count_; }
    std::uint32_t dropped() const { return dropped_; }

  private:
    hal::Console& console_;
    char queue_[kCapacity] = {};
    std::size_t first_ = 0;
    std::size_t count_ = 0;
    std::uint32_t dropped_ = 0;
};

}  // namespace mitpar::firmware::servo

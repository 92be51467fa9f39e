// hal::Clock on an MC68230 timer of its own, for a board without a tick (the learner):
// the counter runs down through all 24 bits without interrupts (TOUT off, roll-over at
// zero), and now() extends what it has counted since start() to 64 bits.
//
// now() must run at least once per counter wrap (2^24 prescaled clocks, 67 s at the
// tabled 8 MHz) and from one context only: the background loop that owns the clock.
// The counter is read a byte at a time while it counts, so a borrow between two bytes
// can tear a read by 256 counts or more; a read is taken only when a second one agrees
// with it to within a few counts.
#pragma once

#include <cstdint>

#include "board/common/bus.hpp"
#include "board/common/byte_registers.hpp"
#include "board/mvme340/board_table.hpp"
#include "hal/status.hpp"
#include "hal/time.hpp"

namespace mitpar::board::mvme340 {

template <Bus B>
class Mc68230CounterClock final : public hal::Clock {
  public:
    Mc68230CounterClock(B& bus, std::uint32_t base, std::uint32_t clock_hz = kPitClockHz)
        : bus_(bus), regs_(bus, base), clock_hz_(clock_hz) {}

    // Halts the timer, preloads all ones and runs it. kInvalidArgument unless the clock
    // is a whole number of MHz (the count converts to microseconds exactly).
    hal::Status start() {
        if (clock_hz_ == 0 || clock_hz_ % 1'000'000 != 0) {
            return hal::Status::kInvalidArgument;
        }
        regs_.set(reg::kTcr, 0);
        // Until its first prescaled clock loads the preload, the counter holds what it
        // held when halted (0 after reset). Counting from there, that load reads as one
        // count from 0, and as a one-off step of under one wrap otherwise: the epoch
        // moves, the clock stays monotonic.
        last_ = read_once();
        counts_ = 0;
        regs_.set(reg::kCprh, 0xFF);
        regs_.set(reg::kCprm, 0xFF);
        regs_.set(reg::kCprl, 0xFF);
        regs_.set(reg::kTsr, kTsrZeroDetect);
        regs_.set(reg::kTcr, kTcrRollOver | kTcrClockPrescaled | kTcrEnable);
        started_ = true;
        return bus_status(bus_);
    }

    hal::Microseconds now() const override {
        if (!started_) {
            return 0;
        }
        const std::uint32_t counter = read_counter();
        counts_ += (last_ - counter) & kCounterMax;
        last_ = counter;
        return counts_ * kPrescaler / (clock_hz_ / 1'000'000);
    }

  private:
    // Two reads a few counts apart are both whole: a torn one is 255 counts or more off.
    static constexpr std::uint32_t kAgreement = 16;
    static constexpr unsigned kReadTries = 4;

    std::uint32_t read_once() const {
        return std::uint32_t{regs_.get(reg::kCntrh)} << 16 |
               std::uint32_t{regs_.get(reg::kCntrm)} << 8 | regs_.get(reg::kCntrl);
    }
    std::uint32_t read_counter() const {
        std::uint32_t previous = read_once();
        for (unsigned i = 0; i < kReadTries; ++i) {
            const std::uint32_t current = read_once();
            if (((previous - current) & kCounterMax) <= kAgreement) {
                return current;
            }
            previous = current;
        }
        return previous;
    }

    B& bus_;
    ByteRegisters<B, kLane> regs_;
    std::uint32_t clock_hz_;
    bool started_ = false;
    mutable std::uint32_t last_ = 0;
    mutable std::uint64_t counts_ = 0;
};

}  // namespace mitpar::board::mvme340

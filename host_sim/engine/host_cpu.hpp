// The two HAL services a processor board gets from the simulation itself rather than a
// device model: its clock (the scheduler's time) and its interrupt mask (which the
// scheduler honours when it delivers a request).
#pragma once

#include <cstdint>

#include "hal/interrupts.hpp"
#include "hal/time.hpp"
#include "host_sim/engine/sim_time.hpp"

namespace mitpar::engine {

class SimClock final : public hal::Clock {
  public:
    explicit SimClock(const SimTime& now) : now_(now) {}
    hal::Microseconds now() const override { return now_ / kMicrosecond; }

  private:
    const SimTime& now_;
};

// The 68020 status-register mask as a number: requests at or below it wait. Handlers run
// to completion in lockstep, so nothing ever preempts a critical section; the mask only
// matters when an image leaves it raised across passes.
class SimInterruptControl final : public hal::InterruptControl {
  public:
    static constexpr std::uint32_t kAllMasked = 7;

    std::uint32_t disable() override {
        const std::uint32_t previous = mask_;
        mask_ = kAllMasked;
        return previous;
    }
    void restore(std::uint32_t previous) override { mask_ = previous; }
    bool accepts(unsigned level) const { return (level > mask_) | (level == kAllMasked); }

  private:
    std::uint32_t mask_ = 0;
};

}  // namespace mitpar::engine

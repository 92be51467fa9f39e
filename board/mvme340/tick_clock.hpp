// hal::Clock from the board's own tick timer: the time its expiries have covered. One
// tick period is its resolution (the images ask for ms: heartbeats, time-outs); it
// reads 0 until the tick starts and stands still while it is stopped.
#pragma once

#include "board/common/bus.hpp"
#include "board/mvme340/timer_tick.hpp"
#include "hal/interrupts.hpp"
#include "hal/time.hpp"

namespace mitpar::board::mvme340 {

template <Bus B>
class TickClock final : public hal::Clock {
  public:
    TickClock(const Mc68230Tick<B>& tick, hal::InterruptControl& interrupts)
        : tick_(tick), interrupts_(interrupts) {}

    hal::Microseconds now() const override {
        // The tick ISR writes the 64-bit count: a background read could be torn.
        hal::CriticalSection masked(interrupts_);
        return tick_.elapsed();
    }

  private:
    const Mc68230Tick<B>& tick_;
    hal::InterruptControl& interrupts_;
};

}  // namespace mitpar::board::mvme340

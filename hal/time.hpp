// Time is a service: firmware never reads a wall clock. On the boards it comes from a
// hardware timer; on the host only the lockstep simulation advances it.
#pragma once

#include <cstdint>

#include "hal/status.hpp"

namespace mitpar::hal {

using Microseconds = std::uint64_t;

class Clock {
  public:
    virtual Microseconds now() const = 0;

  protected:
    ~Clock() = default;
};

// A fixed-rate tick (the servo loop, the force sampling). The handler runs in
// interrupt context on the boards: keep it short and leave the 68881 alone unless the
// tick saves its context (see the board's tick driver).
using TickHandler = void (*)(void* context);

class PeriodicTick {
  public:
    virtual Status start(Microseconds period, TickHandler handler, void* context) = 0;
    virtual void stop() = 0;
    virtual Microseconds period() const = 0;

  protected:
    ~PeriodicTick() = default;
};

}  // namespace mitpar::hal

// Result of a HAL operation. Firmware has no exceptions: every call that can fail
// says how, and the caller decides (on the servo side: when in doubt, amplifiers off).
#pragma once

namespace mitpar::hal {

enum class Status {
    kOk,
    kNotReady,         // no data yet (poll again), e.g. a conversion still running
    kTimeout,          // a device did not answer within its bound
    kBusError,         // the bus access itself failed (no device, VME time-out)
    kInvalidArgument,  // channel, gain or value out of range
    kOverflow,         // a fixed capacity is full; nothing was written
    kCorrupt,          // data failed its integrity check; nothing was used
};

const char* to_string(Status status);

}  // namespace mitpar::hal

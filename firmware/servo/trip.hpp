// Why the servo went to its safe state (amplifiers off, DACs at 0 V), as latched by the
// safety supervisor: the first cause wins until an explicit reset.
#pragma once

#include <cstdint>

#include "hal/status.hpp"

namespace mitpar::firmware::servo {

enum class TripCause : std::uint8_t {
    kNone,
    kHeartbeatLost,   // the learner's heartbeat counter stopped changing
    kForceOverload,   // the force/IO board reported an overload
    kFollowingError,  // |set point - position| above the axis's limit
    kFrozenEncoder,   // encoder unchanged while the drive was large
    kHalError,        // a device call on the tick failed (bus error, timeout, ...)
};

inline constexpr std::uint8_t kNoAxis = 0xFF;

struct Trip {
    TripCause cause = TripCause::kNone;
    std::uint8_t axis = kNoAxis;                // the axis concerned, if any
    hal::Status hal_status = hal::Status::kOk;  // for kHalError
    std::uint32_t tick = 0;                     // the tick that latched it
};

const char* to_string(TripCause cause);

}  // namespace mitpar::firmware::servo

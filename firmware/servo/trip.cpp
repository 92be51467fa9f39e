#include "firmware/servo/trip.hpp"

namespace mitpar::firmware::servo {

const char* to_string(TripCause cause) {
    switch (cause) {
        case TripCause::kNone:
            return "none";
        case TripCause::kHeartbeatLost:
            return "learner heartbeat lost";
        case TripCause::kForceOverload:
            return "force overload";
        case TripCause::kFollowingError:
            return "following error";
        case TripCause::kFrozenEncoder:
            return "frozen encoder";
        case TripCause::kHalError:
            return "hal error";
    }
    return "unknown trip";
}

}  // namespace mitpar::firmware::servo

#include "firmware/servo/servo_status.hpp"

namespace mitpar::firmware::servo {

const char* to_string(ServoState state) {
    switch (state) {
        case ServoState::kUninitialised:
            return "uninitialised";
        case ServoState::kDisabled:
            return "disabled";
        case ServoState::kRunning:
            return "running";
        case ServoState::kTripped:
            return "tripped";
    }
    return "unknown state";
}

const char* to_string(AmplifierState state) {
    switch (state) {
        case AmplifierState::kOff:
            return "off";
        case AmplifierState::kOn:
            return "on";
        case AmplifierState::kUnknown:
            return "unknown";
    }
    return "unknown";
}

}  // namespace mitpar::firmware::servo

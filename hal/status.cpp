#include "hal/status.hpp"

namespace mitpar::hal {

const char* to_string(Status status) {
    switch (status) {
        case Status::kOk:
            return "ok";
        case Status::kNotReady:
            return "not ready";
        case Status::kTimeout:
            return "timeout";
        case Status::kBusError:
            return "bus error";
        case Status::kInvalidArgument:
            return "invalid argument";
        case Status::kOverflow:
            return "overflow";
        case Status::kCorrupt:
            return "corrupt";
    }
    return "unknown status";
}

}  // namespace mitpar::hal

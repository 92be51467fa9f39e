// What a composition's init sequence reports: the first device that failed, and how.
#pragma once

#include "hal/status.hpp"

namespace mitpar::board::cage {

struct InitResult {
    const char* failed = nullptr;  // the device whose initialisation failed; null: all did
    hal::Status status = hal::Status::kOk;

    bool ok() const { return failed == nullptr; }
};

// The sequence's next step: kOk goes on, anything else names the device.
inline bool init_step(InitResult& result, const char* device, hal::Status status) {
    if (status != hal::Status::kOk) {
        result = {device, status};
    }
    return status == hal::Status::kOk;
}

}  // namespace mitpar::board::cage

#include "firmware/force_io/overload_monitor.hpp"

#include <cmath>
#include <cstdlib>

namespace mitpar::firmware::force_io {

const char* to_string(AbortReason reason) {
    switch (reason) {
        case AbortReason::kNone:
            return "none";
        case AbortReason::kOverload:
            return "overload";
        case AbortReason::kSaturation:
            return "saturated";
        case AbortReason::kDisconnected:
            return "sensor disconnected";
    }
    return "?";
}

AbortEvent check_overload(const OverloadConfig& config, const RawCounts& raw,
                          const Wrench& forces) {
    for (std::size_t j = 0; j < kRawChannels; ++j) {
        if (std::abs(static_cast<int>(raw[j])) >= config.saturation_counts) {
            return AbortEvent{AbortReason::kSaturation, static_cast<WrenchComponent>(j),
                              static_cast<float>(raw[j])};
        }
    }
    for (std::size_t i = 0; i < kWrenchComponents; ++i) {
        if (!(std::fabs(forces[i]) <= config.limits[i])) {  // NaN counts as over
            return AbortEvent{AbortReason::kOverload, static_cast<WrenchComponent>(i), forces[i]};
        }
    }
    return AbortEvent{};
}

bool LivenessMonitor::expired(hal::Microseconds now) {
    if (connected_ && now > last_frame_ && now - last_frame_ > allowed_) {
        connected_ = false;
        return true;
    }
    return false;
}

}  // namespace mitpar::firmware::force_io

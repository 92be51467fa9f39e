// Hard limits that abort the assembly (servo and learner): a force or moment over its
// limit, a raw channel at the converter's end (the decoupled value is then wrong), or a
// sensor that stopped sending. These are sensor protection, not the learner's
// FORCE_LIMIT (eq. 2.1), which is a branching condition.
#pragma once

#include <cstdint>

#include "firmware/force_io/jr3_stream.hpp"
#include "firmware/force_io/wrench.hpp"
#include "hal/time.hpp"

namespace mitpar::firmware::force_io {

enum class AbortReason { kNone, kOverload, kSaturation, kDisconnected };

const char* to_string(AbortReason reason);

struct AbortEvent {
    AbortReason reason = AbortReason::kNone;
    WrenchComponent component = WrenchComponent::kFx;  // kOverload: the component; kSaturation: the
                                                       // raw channel (1-6 -> Fx-Mz)
    float value = 0.0F;  // kOverload: lb or in·lb; kSaturation: raw counts

    explicit operator bool() const { return reason != AbortReason::kNone; }
};

struct OverloadConfig {
    // |force| above this aborts: 90 % of the thesis sensor's full scale.
    Wrench limits{22.5F, 22.5F, 45.0F, 45.0F, 45.0F, 45.0F};
    // |raw counts| at or above this is saturation (full scale is 16384).
    std::int16_t saturation_counts = 16320;
};

// The first saturated channel, else the first axis over its limit, else none.
AbortEvent check_overload(const OverloadConfig& config, const RawCounts& raw, const Wrench& forces);

// "Sensor disconnected": no complete frame for more than frames_allowed frame periods.
class LivenessMonitor {
  public:
    void configure(hal::Microseconds frame_period, std::uint32_t frames_allowed) {
        allowed_ = frame_period * frames_allowed;
    }
    void start(hal::Microseconds now) {
        last_frame_ = now;
        connected_ = true;
    }
    void frame(hal::Microseconds now) {
        last_frame_ = now;
        connected_ = true;
    }
    // True once, when the silence first exceeds the allowance.
    bool expired(hal::Microseconds now);
    bool connected() const { return connected_; }

  private:
    hal::Microseconds allowed_ = 0;
    hal::Microseconds last_frame_ = 0;
    bool connected_ = true;
};

}  // namespace mitpar::firmware::force_io

#include "firmware/servo/axis_config.hpp"

#include "firmware/servo/fixed_point.hpp"

namespace mitpar::firmware::servo {

namespace {

constexpr float kPi = 3.14159265f;

// Every motor carries a 4000 count/rev encoder: the thesis gives it for Tilt (4000
// counts/rev through 15:1 = 60,000 counts/rev) and its "0.0005 inch = 2 counts" on the
// ball-screw axes agrees with 4000 counts per 1 in lead.
constexpr float kMotorCountsPerRev = 4000.0f;
constexpr float kCountsPerRadPerRatio = kMotorCountsPerRev / (2.0f * kPi);

// Travel: the thesis's workspace (12 x 22 x 16 in) centred on the encoder zero, which
// assumes homing presets the counters at mid-travel. Rotary travel is a placeholder.
// Rates and following-error limits are starting values: 2 in/s and 0.10 in on the
// linear axes, 1 rad/s and 0.05 rad on the rotary ones; 0.002 (in or rad) is the
// thesis's acceptable servo error.
constexpr AxisLimits limits(float max_rate, float following_error, float travel) {
    return {.max_rate = max_rate,
            .following_error = following_error,
            .travel_min = -travel / 2.0f,
            .travel_max = travel / 2.0f,
            .dac_volts = 10.0f,
            .in_position = 0.002f};
}
constexpr AxisLimits linear_limits(float travel) {
    return limits(2.0f, 0.10f, travel);
}
constexpr AxisLimits rotary_limits(float travel) {
    return limits(1.0f, 0.05f, travel);
}

// A frozen count only means a frozen encoder when the drive is more than any load short of
// a force overload (force_io aborts on those) could hold against the stiction: X, 22.5 lb
// is 1.2 V plus 0.6 V of stiction; Z, 45 lb is 7.5 V plus 1.5 V, so only the DAC's limit
// (10 V) is sure for Z. A stiff axis held by a contact sits still at a few volts without
// anything being broken.
constexpr FrozenEncoderLimit kFrozen{.drive_volts = 3.0f, .ticks = 25};
constexpr FrozenEncoderLimit kFrozenZ{.drive_volts = 9.9f, .ticks = 25};

}  // namespace

ServoConfig default_servo_config() {
    // Gains for a current-mode amplifier. The contact axes are stiff enough to hold the
    // thesis's acceptable servo error, 0.002 in (§A: "the proportional gains had to be set
    // quite high in order to overcome the erratic levels of coulomb friction"), against the
    // plant's stiction estimate: X 12 lb at 18.9 lb/V needs >= 318 V/in, 400 gives ~30 Hz;
    // Z 9 lb at 6 lb/V needs >= 750 V/in, 900 gives ~40 Hz; both with damping ~0.8. Y, Spin and
    // Pan, idle in the assembly plane, keep ~9 Hz starting values. Tilt keeps the thesis's 0.5
    // in-lb/count at an assumed 108 in-lb/V at the table: 48 V/rad.
    return ServoConfig{
        .axes = {{
            {"in", kMotorCountsPerRev / 1.0f, {400.0f, 3.4f}, linear_limits(12.0f), kFrozen},
            {"in", kMotorCountsPerRev / 1.0f, {40.0f, 1.2f}, linear_limits(22.0f), kFrozen},
            // Rack and pinion, 1 in pitch diameter: pi inches per motor revolution.
            {"in",
             kMotorCountsPerRev / (kPi * 1.0f),
             {900.0f, 5.7f},
             linear_limits(16.0f),
             kFrozenZ},
            {"rad",
             kCountsPerRadPerRatio * 1.0f,
             {20.0f, 0.6f},
             rotary_limits(20.0f * 2.0f * kPi),
             kFrozen},
            {"rad",
             kCountsPerRadPerRatio * 10.0f,
             {40.0f, 1.2f},
             rotary_limits(2.0f * kPi),
             kFrozen},
            {"rad",
             kCountsPerRadPerRatio * 15.0f,
             {48.0f, 1.2f},
             rotary_limits(kPi / 2.0f),
             kFrozen},
        }},
        .tick_period_us = 1000,
        .heartbeat_timeout_us = 50'000,
        .estimator_bandwidth_hz = 200.0f,
    };
}

namespace {

// The tick's Q8 sums stay in 32 bits within these (fixed_point.hpp); a float target
// there resolves a quarter count or better.
constexpr auto kMaxTravel = static_cast<float>(kMaxTravelCounts);
constexpr auto kMaxFollowingError = static_cast<float>(kMaxFollowingErrorCounts);

bool axis_valid(const AxisConfig& axis, float tick_hz) {
    const AxisLimits& l = axis.limits;
    const bool positive = axis.counts_per_unit > 0.0f && axis.gains.kp > 0.0f &&
                          axis.gains.kd >= 0.0f && axis.gains.rate_weight >= 0.0f &&
                          axis.gains.rate_weight <= 1.0f && l.max_rate > 0.0f &&
                          l.following_error > 0.0f && l.dac_volts > 0.0f && l.in_position > 0.0f &&
                          axis.frozen.drive_volts > 0.0f && axis.frozen.ticks > 0;
    const float max_travel = kMaxTravel / axis.counts_per_unit;
    const bool travel = l.travel_min < l.travel_max && l.travel_min >= -max_travel &&
                        l.travel_max <= max_travel &&
                        l.following_error * axis.counts_per_unit <= kMaxFollowingError;
    // A frozen-encoder threshold above the saturation could never be reached, and a
    // set-point step per tick beyond the following-error limit would trip every move.
    const bool consistent = axis.frozen.drive_volts < l.dac_volts &&
                            l.in_position < l.following_error &&
                            l.max_rate / tick_hz < l.following_error;
    return positive && travel && consistent && axis.unit != nullptr;
}

}  // namespace

hal::Status validate(const ServoConfig& config) {
    if (config.tick_period_us == 0 || config.tick_period_us > 1000 ||
        config.heartbeat_timeout_us < config.tick_period_us ||
        !(config.estimator_bandwidth_hz > 0.0f)) {
        return hal::Status::kInvalidArgument;
    }
    const float tick_hz = 1.0e6f / static_cast<float>(config.tick_period_us);
    if (config.estimator_bandwidth_hz >= tick_hz / 2.0f) {
        return hal::Status::kInvalidArgument;
    }
    for (const AxisConfig& axis : config.axes) {
        if (!axis_valid(axis, tick_hz)) {
            return hal::Status::kInvalidArgument;
        }
    }
    return hal::Status::kOk;
}

unsigned first_axis_outside_travel(const ServoConfig& config, const AxisPositions& target) {
    for (unsigned i = 0; i < kAxisCount; ++i) {
        const AxisLimits& l = config.axes[i].limits;
        // Written so that a NaN fails too.
        if (!(target[i] >= l.travel_min && target[i] <= l.travel_max)) {
            return i;
        }
    }
    return kAxisCount;
}

}  // namespace mitpar::firmware::servo

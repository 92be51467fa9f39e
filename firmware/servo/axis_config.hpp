// The control law's numbers for each axis of MITPAR (hal/axis.hpp): scaling, gains and
// limits. Where an axis is wired is the composition's (hal::ServoPlatform::axes). Data
// only; the controller turns it into per-tick coefficients once, at init.
#pragma once

#include <array>
#include <cstdint>

#include "hal/axis.hpp"
#include "hal/status.hpp"
#include "hal/time.hpp"

namespace mitpar::firmware::servo {

using hal::Axis;
using hal::kAxisCount;

// Positions of all axes in engineering units (in for X, Y, Z; rad for Spin, Pan, Tilt).
using AxisPositions = std::array<float, kAxisCount>;

// Drive = kp (set point - position) + kd (rate_weight * set-point rate - velocity).
// A rate weight of 1 is PD on the error, whose zero at -kp/kd overshoots short moves
// (15 % on a 0.010 in move with the defaults); 0 is D on the measurement alone, which
// lags a 2 in/s ramp by 0.06 in. 0.5 keeps both small (< 1 %, 0.03 in).
struct PdGains {
    float kp;                  // volts per unit of position error
    float kd;                  // volts per unit/s of velocity error
    float rate_weight = 0.5f;  // share of the set point's rate in the D term, 0..1
};

struct AxisLimits {
    float max_rate;         // set-point slew, units/s
    float following_error;  // |set point - position| above this trips, units
    float travel_min;       // targets outside [travel_min, travel_max] are refused, units
    float travel_max;
    float dac_volts;    // drive saturation, volts (at most the converter's range)
    float in_position;  // |following error| at or below this counts as arrived, units
};

// The encoder is taken as frozen when it does not change for `ticks` ticks in a row
// while the previous tick's drive was at least `drive_volts`.
struct FrozenEncoderLimit {
    float drive_volts;
    std::uint16_t ticks;
};

struct AxisConfig {
    const char* unit;
    float counts_per_unit;
    PdGains gains;
    AxisLimits limits;
    FrozenEncoderLimit frozen;
};

struct ServoConfig {
    std::array<AxisConfig, kAxisCount> axes;
    hal::Microseconds tick_period_us;
    hal::Microseconds heartbeat_timeout_us;  // learner heartbeat older than this trips
    float estimator_bandwidth_hz;            // both alpha-beta poles at this frequency
};

// The robot as Appendix A of the thesis describes it (see axis_config.cpp for which
// numbers are the thesis's and which are starting values to tune on the robot).
ServoConfig default_servo_config();

// kInvalidArgument when a value cannot work: non-positive scale, gains or limits, a
// tick slower than 1 kHz, travel beyond kMaxTravelCounts or a following-error limit beyond
// kMaxFollowingErrorCounts (what the tick's 32-bit sums hold, fixed_point.hpp).
hal::Status validate(const ServoConfig& config);

// The first axis whose target is outside its travel (a NaN is), or kAxisCount if none.
unsigned first_axis_outside_travel(const ServoConfig& config, const AxisPositions& target);

}  // namespace mitpar::firmware::servo

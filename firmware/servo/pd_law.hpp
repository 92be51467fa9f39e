// The PD law in the units the tick works in (counts, counts per tick, volts), with the
// drive saturated to the axis's limit.
#pragma once

#include "firmware/servo/axis_config.hpp"

namespace mitpar::firmware::servo {

struct PdCoefficients {
    float kp;           // volts per count
    float kd;           // volts per (count/tick)
    float rate_weight;  // share of the set point's rate in the D term
    float limit_volts;  // |drive| never exceeds this
};

PdCoefficients pd_coefficients(const AxisConfig& axis, float tick_hz);

// Clamps to [-limit, +limit]; a NaN (which validated inputs cannot produce) becomes 0 V.
inline float saturate(float volts, float limit) {
    if (volts > limit) {
        return limit;
    }
    if (volts < -limit) {
        return -limit;
    }
    return volts == volts ? volts : 0.0f;
}

// error in counts; rates in counts per tick.
inline float pd_volts(const PdCoefficients& c, float error, float set_point_rate, float velocity) {
    return saturate(c.kp * error + c.kd * (c.rate_weight * set_point_rate - velocity),
                    c.limit_volts);
}

}  // namespace mitpar::firmware::servo

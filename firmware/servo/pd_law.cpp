#include "firmware/servo/pd_law.hpp"

namespace mitpar::firmware::servo {

PdCoefficients pd_coefficients(const AxisConfig& axis, float tick_hz) {
    return {.kp = axis.gains.kp / axis.counts_per_unit,
            .kd = axis.gains.kd * tick_hz / axis.counts_per_unit,
            .rate_weight = axis.gains.rate_weight,
            .limit_volts = axis.limits.dac_volts};
}

}  // namespace mitpar::firmware::servo

#include "firmware/servo/pd_law.hpp"

namespace mitpar::firmware::servo {

PdCoefficients pd_coefficients(const AxisConfig& axis, float tick_hz) {
    return {axis.gains.kp / axis.counts_per_unit, axis.gains.kd * tick_hz / axis.counts_per_unit,
            axis.limits.dac_volts};
}

}  // namespace mitpar::firmware::servo

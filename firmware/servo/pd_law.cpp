#include "firmware/servo/pd_law.hpp"

namespace mitpar::firmware::servo {

namespace {

// A gain in DAC counts per unit of its input as Q16; false when it does not fit.
bool gain_q16(float dac_counts_per_input, std::int32_t& out) {
    const float q16 = dac_counts_per_input * static_cast<float>(kGainOne);
    if (!(q16 > -2147483520.0f && q16 < 2147483520.0f)) {
        return false;
    }
    out = round_to_int32(q16);
    return true;
}

}  // namespace

hal::Status pd_coefficients(const AxisConfig& axis, float tick_hz, const DacScale& dac,
                            PdCoefficients& out) {
    // Volts per count and per count/tick, then DAC counts for each volt.
    const float kp = axis.gains.kp / axis.counts_per_unit * dac.counts_per_volt;
    const float kd = axis.gains.kd * tick_hz / axis.counts_per_unit * dac.counts_per_volt;
    if (!gain_q16(kp, out.kp_q16) || !gain_q16(kd, out.kd_q16) ||
        !gain_q16(kd * axis.gains.rate_weight, out.k_rate_q16)) {
        return hal::Status::kInvalidArgument;
    }
    // The axis's volt limit, never beyond the converter's.
    const float volts =
        axis.limits.dac_volts < dac.max_volts ? axis.limits.dac_volts : dac.max_volts;
    const std::int32_t limit = round_to_int32(volts * dac.counts_per_volt);
    out.max_counts = static_cast<std::int16_t>(limit < dac.max_counts ? limit : dac.max_counts);
    out.min_counts = static_cast<std::int16_t>(-limit > dac.min_counts ? -limit : dac.min_counts);
    return hal::Status::kOk;
}

}  // namespace mitpar::firmware::servo

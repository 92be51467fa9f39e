#include "firmware/servo/dac_scale.hpp"

namespace mitpar::firmware::servo {

hal::Status dac_scale_for(const hal::AnalogRange& range, DacScale& scale) {
    const float span = range.max_volts - range.min_volts;
    const float asymmetry = range.max_volts + range.min_volts;
    if (range.bits < 2 || range.bits > 16 || !(span > 0.0f) ||
        asymmetry * asymmetry > 1.0e-6f * span * span) {
        return hal::Status::kInvalidArgument;
    }
    const std::int32_t codes = std::int32_t{1} << range.bits;
    scale.counts_per_volt = static_cast<float>(codes) / span;
    scale.max_volts = range.max_volts;
    scale.min_counts = static_cast<std::int16_t>(-codes / 2);
    scale.max_counts = static_cast<std::int16_t>(codes / 2 - 1);
    return hal::Status::kOk;
}

}  // namespace mitpar::firmware::servo

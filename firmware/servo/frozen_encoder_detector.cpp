#include "firmware/servo/frozen_encoder_detector.hpp"

namespace mitpar::firmware::servo {

hal::Status frozen_drive_counts(const FrozenEncoderLimit& limit, const DacScale& dac,
                                std::int16_t max_counts, std::int16_t& out) {
    // The least whole count at or above volts x counts per volt; counts_per_volt is a
    // float (204.8 is not exact), so a product within 1/1000 count of a whole count is
    // taken as that count (5 V is 1024 counts on a 12-bit +-10 V converter, not 1025).
    const float exact = limit.drive_volts * dac.counts_per_volt - 0.001f;
    if (!(exact > 0.0f && exact < static_cast<float>(max_counts))) {
        return hal::Status::kInvalidArgument;
    }
    auto counts = static_cast<std::int16_t>(exact);
    counts = static_cast<std::int16_t>(static_cast<float>(counts) < exact ? counts + 1 : counts);
    out = counts;
    return hal::Status::kOk;
}

}  // namespace mitpar::firmware::servo

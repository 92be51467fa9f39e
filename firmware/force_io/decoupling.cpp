#include "firmware/force_io/decoupling.hpp"

namespace mitpar::firmware::force_io {

hal::Status validate(const Jr3Calibration& calibration) {
    for (const float full_scale : calibration.full_scale) {
        if (!(full_scale > 0.0F)) {
            return hal::Status::kInvalidArgument;
        }
    }
    return hal::Status::kOk;
}

Wrench decouple(const Jr3Calibration& calibration, const RawCounts& raw) {
    float counts_in[kRawChannels];
    for (std::size_t j = 0; j < kRawChannels; ++j) {
        counts_in[j] = static_cast<float>(raw[j]);
    }
    // Full scale is 2^14 counts: scaling by its reciprocal is exact, and no division.
    constexpr float kPerCount = 1.0F / static_cast<float>(kFullScaleCounts);
    static_assert(kFullScaleCounts == 1 << 14);
    Wrench out{};
    for (std::size_t i = 0; i < kWrenchComponents; ++i) {
        float counts = 0.0F;
        for (std::size_t j = 0; j < kRawChannels; ++j) {
            counts += calibration.matrix[i][j] * counts_in[j];
        }
        out[i] = counts * (calibration.full_scale[i] * kPerCount);
    }
    return out;
}

}  // namespace mitpar::firmware::force_io

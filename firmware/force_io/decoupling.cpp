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
    Wrench out{};
    for (std::size_t i = 0; i < kAxisCount; ++i) {
        float counts = 0.0F;
        for (std::size_t j = 0; j < kRawChannels; ++j) {
            counts += calibration.matrix[i][j] * static_cast<float>(raw[j]);
        }
        out[i] = counts * (calibration.full_scale[i] / static_cast<float>(kFullScaleCounts));
    }
    return out;
}

}  // namespace mitpar::firmware::force_io

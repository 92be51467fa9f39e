// Volts to converter counts for a bipolar DAC (the DT1401/DT1406 at +-10 V, 12 bits:
// -2048..2047 counts, 0 counts = 0 V), from the range its driver reports.
#pragma once

#include <cstdint>

#include "hal/analog.hpp"
#include "hal/status.hpp"

namespace mitpar::firmware::servo {

struct DacScale {
    float counts_per_volt = 0.0f;
    float max_volts = 0.0f;  // the converter's own limit
    std::int16_t min_counts = 0;
    std::int16_t max_counts = 0;

    std::int16_t to_counts(float volts) const {
        const float c = volts * counts_per_volt;
        if (c >= static_cast<float>(max_counts)) {
            return max_counts;
        }
        if (c <= static_cast<float>(min_counts)) {
            return min_counts;
        }
        return static_cast<std::int16_t>(c >= 0.0f ? c + 0.5f : c - 0.5f);
    }

    float to_volts(std::int16_t counts) const {
        return counts_per_volt > 0.0f ? static_cast<float>(counts) / counts_per_volt : 0.0f;
    }
};

// kInvalidArgument unless the range is symmetric about 0 V (0 counts must be 0 V, the
// safe output) and 2..16 bits wide.
hal::Status dac_scale_for(const hal::AnalogRange& range, DacScale& scale);

}  // namespace mitpar::firmware::servo

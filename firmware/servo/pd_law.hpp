// The PD law in the units the tick works in: the following error in Q8 counts, rates in
// Q8 and Q16 counts per tick, the drive straight in DAC counts. The gains are folded with
// the DAC's counts per volt once, at init, and the drive is saturated to the tighter of
// the converter's codes and the axis's volt limit in counts.
#pragma once

#include <cstdint>
#include <limits>

#include "firmware/servo/axis_config.hpp"
#include "firmware/servo/dac_scale.hpp"
#include "firmware/servo/fixed_point.hpp"
#include "hal/status.hpp"

namespace mitpar::firmware::servo {

struct PdCoefficients {
    std::int32_t kp_q16;          // DAC counts per count of following error
    std::int32_t kd_q16;          // DAC counts per count/tick of estimated velocity
    std::int32_t k_rate_q16;      // kd x rate weight: per count/tick of the set point's rate
    std::int16_t min_counts = 0;  // the drive's saturation, DAC counts
    std::int16_t max_counts = 0;
};

// kInvalidArgument when a gain does not fit Q16 (32,768 DAC counts per count or more).
hal::Status pd_coefficients(const AxisConfig& axis, float tick_hz, const DacScale& dac,
                            PdCoefficients& out);

// The largest inputs the law takes: the following error the tick keeps (kMaxErrorQ8, plus
// a step) and the largest step and velocity (fixed_point.hpp, velocity_estimator.hpp).
inline constexpr std::int32_t kMaxLawErrorQ8 = std::int32_t{1} << 30;
inline constexpr std::int32_t kMaxLawRateQ8 = kMaxFollowingErrorCounts * kPositionOne;
inline constexpr std::int32_t kMaxLawVelocityQ16 = std::int32_t{1} << 28;
static_assert(kMaxErrorQ8 + kMaxLawRateQ8 <= kMaxLawErrorQ8);
// The products are 64 bits: |gain| < 2^31 times |error| <= 2^30 (Q8 -> Q24), times
// |set-point rate| <= 2^28 (Q8 -> Q24), times |velocity| <= 2^28 (Q16 -> Q32, >> 8 to Q24).
static_assert((std::int64_t{1} << 61) + (std::int64_t{1} << 59) + (std::int64_t{1} << 51) +
                      (std::int64_t{1} << 23) <=
                  std::numeric_limits<std::int64_t>::max(),
              "the PD law's sum must fit 64 bits");

// drive = kp error + k_rate set-point rate - kd velocity, rounded to the nearest count and
// saturated. Q24 DAC counts inside; the saturation looks at the sum's upper word first, so
// only a sum within 2^31 counts is narrowed to 32 bits.
inline std::int16_t pd_counts(const PdCoefficients& c, std::int32_t error_q8,
                              std::int32_t set_point_rate_q8, std::int32_t velocity_q16) {
    // A term whose input is 0 skips its multiply: an axis at rest on its set point, or
    // not slewing, costs no 45-clock MULS.L for it.
    std::int64_t q24 = std::int64_t{1} << 23;  // rounds to nearest, halves up
    if (error_q8 != 0) {
        q24 += static_cast<std::int64_t>(c.kp_q16) * error_q8;
    }
    if (set_point_rate_q8 != 0) {
        q24 += static_cast<std::int64_t>(c.k_rate_q16) * set_point_rate_q8;
    }
    if (velocity_q16 != 0) {
        q24 -= (static_cast<std::int64_t>(c.kd_q16) * velocity_q16) >> 8;
    }
    // q24 >> 24 fits 32 bits when q24 >> 32 is within [-2^7, 2^7).
    const auto upper = static_cast<std::int32_t>(q24 >> 32);
    if (upper >= 128) {
        return c.max_counts;
    }
    if (upper < -128) {
        return c.min_counts;
    }
    const auto counts = static_cast<std::int32_t>(q24 >> 24);
    return static_cast<std::int16_t>(saturate(counts, c.min_counts, c.max_counts));
}

}  // namespace mitpar::firmware::servo

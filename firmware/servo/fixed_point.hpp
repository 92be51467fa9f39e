// The servo tick's integer arithmetic: the Q formats its state is kept in, the bounds that
// keep its sums in 32 bits, and the rounding multiply and the saturation between them. The
// tick runs in integers because the 68881 costs 50-90 clocks an operation plus the
// transfer to and from it, where the 68020 adds in 2 and multiplies 32 x 32 -> 64 bits in
// about 45; floats stay in init() and in the conversions to and from engineering units
// (targets, status, console, messages).
//
// Q8 counts: following errors, set-point steps, the slew left to a target. Eight fractional
// bits resolve the slowest axis's step (Spin, 0.64 count a tick) to 0.1 %. Q16 counts per
// tick: the velocity estimate and the estimator's offset, to 1.5e-5 count. Q16 gains: the
// alpha-beta gains (at most 1) and the PD gains in DAC counts per count.
//
// Set points and targets are kept relative to the latest reading (the following error) and
// to each other (the slew left), never as absolute counts: a 32-bit counter reads anything
// when the amplifiers come on, and its wrap is a difference of two readings.
#pragma once

#include <cstdint>
#include <limits>

namespace mitpar::firmware::servo {

inline constexpr int kPositionFractionBits = 8;
inline constexpr int kRateFractionBits = 16;
inline constexpr int kGainFractionBits = 16;

inline constexpr std::int32_t kPositionOne = std::int32_t{1} << kPositionFractionBits;
inline constexpr std::int32_t kRateOne = std::int32_t{1} << kRateFractionBits;
inline constexpr std::int32_t kGainOne = std::int32_t{1} << kGainFractionBits;

// What validate() (axis_config.hpp) lets a configuration ask for, in counts: travel from
// the counter's zero either way, and a following-error limit (a set-point step is below
// it). 2^21 counts is 524 in on a 4000 count/in axis.
inline constexpr std::int32_t kMaxTravelCounts = std::int32_t{1} << 21;
inline constexpr std::int32_t kMaxFollowingErrorCounts = std::int32_t{1} << 20;
// The slew left to a target, Q8: the travel's whole span (2^30). A target further from the
// set point is refused.
inline constexpr std::int32_t kMaxSlewQ8 = 2 * kMaxTravelCounts * kPositionOne;
// The following error is saturated here (2^21 counts): beyond every limit, so an axis whose
// error saturates has tripped; a tripped axis's drift shows up to this.
inline constexpr std::int32_t kMaxErrorQ8 = 2 * kMaxFollowingErrorCounts * kPositionOne;
// A reading further than this from the last one is taken as this far when the following
// error is brought up to date (2^22 counts): still twice the error's saturation, so the
// error saturates, and trips, as it would have.
inline constexpr std::int32_t kMaxMovedCounts = std::int32_t{1} << 22;
// The error's two updates in 32 bits: a step added to the saturated error (sense_axes),
// then the next reading's move taken off it before it is saturated again (sense_axes).
static_assert(std::int64_t{kMaxErrorQ8} + std::int64_t{kMaxFollowingErrorCounts} * kPositionOne +
                      std::int64_t{kMaxMovedCounts} * kPositionOne <
                  std::int64_t{1} << 31,
              "the following error's updates must fit 32 bits");
// A clamped jump still saturates an error that was within its limit, and a saturated error
// less a step is still beyond every limit: the clamp and the saturation cannot hide a trip.
static_assert(std::int64_t{kMaxMovedCounts - kMaxFollowingErrorCounts} * kPositionOne >=
                  kMaxErrorQ8,
              "a clamped jump must saturate the error");
static_assert(std::int64_t{kMaxErrorQ8} - std::int64_t{kMaxFollowingErrorCounts} * kPositionOne >=
                  std::int64_t{kMaxFollowingErrorCounts} * kPositionOne,
              "a saturated error must stay beyond every limit");

// Counts to Q8 counts, 64 bits (conversions, not the tick).
constexpr std::int64_t to_position_q8(std::int32_t counts) {
    return static_cast<std::int64_t>(counts) * kPositionOne;
}

constexpr std::int32_t saturate(std::int64_t value, std::int32_t low, std::int32_t high) {
    return value > high ? high : value < low ? low : static_cast<std::int32_t>(value);
}
constexpr std::int32_t saturate(std::int32_t value, std::int32_t low, std::int32_t high) {
    return value > high ? high : value < low ? low : value;
}

// fraction_q16 x value, rounded to nearest (halves up), for |fraction_q16| <= kGainOne: the
// product is 64 bits and its result no larger than |value|, so it fits 32.
constexpr std::int32_t mul_fraction_q16(std::int32_t fraction_q16, std::int32_t value) {
    return static_cast<std::int32_t>(
        (static_cast<std::int64_t>(fraction_q16) * value + (kGainOne / 2)) >> kGainFractionBits);
}

// A float to the nearest integer (halves away from zero), saturated to int32; a NaN
// becomes 0. For init() and the conversions of messages, not for the tick.
constexpr std::int32_t round_to_int32(float value) {
    if (!(value == value)) {
        return 0;
    }
    if (value >= 2147483520.0f) {  // the largest float below 2^31
        return std::numeric_limits<std::int32_t>::max();
    }
    if (value <= -2147483648.0f) {
        return std::numeric_limits<std::int32_t>::min();
    }
    return static_cast<std::int32_t>(value >= 0.0f ? value + 0.5f : value - 0.5f);
}

}  // namespace mitpar::firmware::servo

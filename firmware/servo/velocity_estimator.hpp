// Velocity from encoder counts: an alpha-beta tracker (constant-velocity model).
//
// Why this and not a filtered finite difference: the thesis's servos used state
// estimators with LQG-placed poles because the encoders were the only feedback; the
// steady-state Kalman filter of a constant-velocity model is exactly an alpha-beta
// tracker, so this is the same estimator in its cheapest form (two multiplies, no
// divides). With both poles at one radius (critically damped, "fading memory") it has
// a single tuning knob, the bandwidth, and tracks a ramp without the lag a first-order
// filtered difference of equal noise rejection has.
//
// Integer arithmetic (fixed_point.hpp): the state is Q16 counts per tick, kept relative
// to the latest measurement, so its magnitude is the motion of one tick whatever the
// counter reads, and the counter's wrap is a difference of two 32-bit readings.
#pragma once

#include <cstdint>

#include "firmware/servo/fixed_point.hpp"

namespace mitpar::firmware::servo {

struct AlphaBetaGains {
    float alpha;
    float beta;
};

// Both poles at exp(-2 pi f T): alpha = 1 - theta^2, beta = (1 - theta)^2.
AlphaBetaGains critically_damped_gains(float bandwidth_hz, float tick_hz);

class VelocityEstimator {
  public:
    // A reading more than this many counts from the last one is taken as this many: no
    // motor here turns that fast (4096 counts a millisecond is 61,000 rpm of a 4000
    // count/rev encoder), and the bound keeps every sum below in 32 bits.
    static constexpr std::int32_t kMaxCountsPerTick = 4096;
    static constexpr std::int32_t kMaxStateQ16 = kMaxCountsPerTick * kRateOne;  // 2^28
    // The residual, |moved| + |offset| + |velocity|, is at most 3 x 2^28; a gain (at most 1)
    // times it plus the velocity at most 4 x 2^28.
    static_assert(std::int64_t{kMaxStateQ16} * 4 < std::int64_t{1} << 31,
                  "the estimator's sums must fit 32 bits");

    // alpha in (0, 1], beta in [0, 1] (clamped there): Q16 once, here.
    void configure(AlphaBetaGains gains);

    void reset(std::int32_t counts) {
        last_counts_ = counts;
        offset_q16_ = 0;
        velocity_q16_ = 0;
    }

    // Returns the counts moved since the last reading (wrap-safe, unclamped).
    std::int32_t update(std::int32_t counts) {
        const auto moved = static_cast<std::int32_t>(static_cast<std::uint32_t>(counts) -
                                                     static_cast<std::uint32_t>(last_counts_));
        last_counts_ = counts;
        const std::int32_t moved_q16 =
            saturate(moved, -kMaxCountsPerTick, kMaxCountsPerTick) * kRateOne;
        const std::int32_t residual = moved_q16 - (offset_q16_ + velocity_q16_);
        if (residual == 0) {  // an axis at rest: no multiply changes anything
            offset_q16_ = 0;
            return moved;
        }
        velocity_q16_ = saturate(velocity_q16_ + mul_fraction_q16(beta_q16_, residual),
                                 -kMaxStateQ16, kMaxStateQ16);
        // Re-centre on the new measurement: estimate - measurement = (alpha - 1) residual.
        offset_q16_ =
            saturate(mul_fraction_q16(alpha_less_one_q16_, residual), -kMaxStateQ16, kMaxStateQ16);
        return moved;
    }

    // Counts per tick, Q16.
    std::int32_t velocity_q16() const { return velocity_q16_; }
    // Estimated position minus the latest measurement, counts, Q16.
    std::int32_t position_offset_q16() const { return offset_q16_; }
    // Counts per tick (status and tests).
    float velocity() const {
        return static_cast<float>(velocity_q16_) * (1.0f / static_cast<float>(kRateOne));
    }

  private:
    std::int32_t alpha_less_one_q16_ = 0;
    std::int32_t beta_q16_ = 0;
    std::int32_t last_counts_ = 0;
    std::int32_t offset_q16_ = 0;
    std::int32_t velocity_q16_ = 0;
};

}  // namespace mitpar::firmware::servo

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
// The state is kept relative to the latest measurement, so a 32-bit counter of any
// magnitude (and its wrap) costs floats no precision.
#pragma once

#include <cstdint>

namespace mitpar::firmware::servo {

struct AlphaBetaGains {
    float alpha;
    float beta;
};

// Both poles at exp(-2 pi f T): alpha = 1 - theta^2, beta = (1 - theta)^2.
AlphaBetaGains critically_damped_gains(float bandwidth_hz, float tick_hz);

class VelocityEstimator {
  public:
    void configure(AlphaBetaGains gains) { gains_ = gains; }

    void reset(std::int32_t counts) {
        last_counts_ = counts;
        offset_ = 0.0f;
        velocity_ = 0.0f;
    }

    void update(std::int32_t counts) {
        // Wrap-safe difference of two 32-bit counter readings.
        const auto moved = static_cast<std::int32_t>(static_cast<std::uint32_t>(counts) -
                                                     static_cast<std::uint32_t>(last_counts_));
        const float predicted = offset_ + velocity_;
        const float residual = static_cast<float>(moved) - predicted;
        velocity_ += gains_.beta * residual;
        // Re-centre on the new measurement: estimate - measurement = (alpha - 1) residual.
        offset_ = (gains_.alpha - 1.0f) * residual;
        last_counts_ = counts;
    }

    // Counts per tick.
    float velocity() const { return velocity_; }
    // Estimated position minus the latest measurement, counts.
    float position_offset() const { return offset_; }

  private:
    AlphaBetaGains gains_{1.0f, 0.0f};
    std::int32_t last_counts_ = 0;
    float offset_ = 0.0f;
    float velocity_ = 0.0f;
};

}  // namespace mitpar::firmware::servo

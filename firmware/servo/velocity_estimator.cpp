#include "firmware/servo/velocity_estimator.hpp"

#include <cmath>

namespace mitpar::firmware::servo {

AlphaBetaGains critically_damped_gains(float bandwidth_hz, float tick_hz) {
    constexpr float kTwoPi = 6.28318531f;
    const float theta = std::exp(-kTwoPi * bandwidth_hz / tick_hz);
    return {1.0f - theta * theta, (1.0f - theta) * (1.0f - theta)};
}

void VelocityEstimator::configure(AlphaBetaGains gains) {
    const float one = static_cast<float>(kGainOne);
    alpha_less_one_q16_ = saturate(round_to_int32((gains.alpha - 1.0f) * one), -kGainOne, 0);
    beta_q16_ = saturate(round_to_int32(gains.beta * one), 0, kGainOne);
}

}  // namespace mitpar::firmware::servo

#include "firmware/servo/velocity_estimator.hpp"

#include <cmath>

namespace mitpar::firmware::servo {

AlphaBetaGains critically_damped_gains(float bandwidth_hz, float tick_hz) {
    constexpr float kTwoPi = 6.28318531f;
    const float theta = std::exp(-kTwoPi * bandwidth_hz / tick_hz);
    return {1.0f - theta * theta, (1.0f - theta) * (1.0f - theta)};
}

}  // namespace mitpar::firmware::servo

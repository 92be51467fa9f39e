// Set-point slewing: the set point moves toward the target by at most a fixed step per
// tick, so a step in the target becomes a ramp and the set point never jumps. Q8 counts
// (fixed_point.hpp), kept as the slew left from the set point to the target: the caller
// keeps the set point itself (relative to its reading) and adds each step to it.
#pragma once

#include <cstdint>

#include "firmware/servo/fixed_point.hpp"

namespace mitpar::firmware::servo {

class RateLimiter {
  public:
    // 1 .. kMaxFollowingErrorCounts in Q8 (validate() keeps a step below the limit).
    void configure(std::int32_t max_step_q8) { max_step_q8_ = max_step_q8; }

    // The set point on its target (bumpless start).
    void reset() {
        remaining_q8_ = 0;
        step_q8_ = 0;
    }

    // A new target, `remaining_q8` from the set point: |remaining_q8| <= kMaxSlewQ8.
    void set_remaining(std::int32_t remaining_q8) { remaining_q8_ = remaining_q8; }

    // Advances one tick; returns the set point's step.
    std::int32_t step() {
        step_q8_ = saturate(remaining_q8_, -max_step_q8_, max_step_q8_);
        remaining_q8_ -= step_q8_;
        return step_q8_;
    }

    // Target - set point.
    std::int32_t remaining_q8() const { return remaining_q8_; }
    // The set point's velocity over the last step, Q8 counts per tick.
    std::int32_t rate_q8() const { return step_q8_; }
    bool at_target() const { return remaining_q8_ == 0; }

  private:
    std::int32_t max_step_q8_ = 0;
    std::int32_t remaining_q8_ = 0;
    std::int32_t step_q8_ = 0;
};

}  // namespace mitpar::firmware::servo

// Set-point slewing: the set point moves toward the target by at most a fixed step per
// tick, so a step in the target becomes a ramp and the set point never jumps.
#pragma once

namespace mitpar::firmware::servo {

class RateLimiter {
  public:
    void configure(float max_step_per_tick) { max_step_ = max_step_per_tick; }

    // Set point and target both at `position` (bumpless start).
    void reset(float position) {
        set_point_ = position;
        target_ = position;
        step_ = 0.0f;
    }

    void set_target(float target) { target_ = target; }

    // Advances one tick; returns the new set point.
    float step() {
        float d = target_ - set_point_;
        if (d > max_step_) {
            d = max_step_;
        } else if (d < -max_step_) {
            d = -max_step_;
        }
        set_point_ += d;
        step_ = d;
        return set_point_;
    }

    float set_point() const { return set_point_; }
    float target() const { return target_; }
    // The set point's velocity over the last step, units per tick.
    float rate() const { return step_; }
    bool at_target() const { return set_point_ == target_; }

  private:
    float max_step_ = 0.0f;
    float set_point_ = 0.0f;
    float target_ = 0.0f;
    float step_ = 0.0f;
};

}  // namespace mitpar::firmware::servo

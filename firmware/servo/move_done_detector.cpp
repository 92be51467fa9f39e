#include "firmware/servo/move_done_detector.hpp"

#include <math.h>

#include "firmware/servo/fixed_point.hpp"

namespace mitpar::firmware::servo {

void MoveDoneDetector::configure(const MoveDoneConfig& config, const ServoConfig& servo) {
    const float tick_hz = 1.0e6f / static_cast<float>(servo.tick_period_us);
    for (unsigned i = 0; i < kPoseAxisCount; ++i) {
        const unsigned axis = kPoseAxes[i];
        const bool rotary = axis == hal::index_of(Axis::kTilt);
        const float counts_per_unit = servo.axes[axis].counts_per_unit;
        const float position = rotary ? config.position_rad : config.position_in;
        const float rest = rotary ? config.rest_rad_per_s : config.rest_in_per_s;
        // Rounded down: what was within the tolerance in units is within it in counts.
        tolerance_[i].position_q8 =
            round_to_int32(floorf(position * counts_per_unit * static_cast<float>(kPositionOne)));
        tolerance_[i].rest_q16 =
            round_to_int32(floorf(rest * counts_per_unit / tick_hz * static_cast<float>(kRateOne)));
        still_[i].configure(config.still_band_counts);
    }
    ticks_ = config.ticks;
    stalled_ticks_ = config.stalled_ticks;
    timeout_ticks_ = config.timeout_ticks;
    restart();
}

void MoveDoneDetector::restart() {
    arrived_ticks_ = 0;
    at_target_ticks_ = 0;
    for (StillDetector& still : still_) {
        still.restart(0);
    }
}

MoveVerdict MoveDoneDetector::update(const std::array<AxisMotion, kPoseAxisCount>& pose) {
    bool arrived = true;
    bool at_targets = true;
    std::uint32_t still_ticks = stalled_ticks_;
    for (unsigned i = 0; i < kPoseAxisCount; ++i) {
        const AxisMotion& m = pose[i];
        const PoseTolerance& t = tolerance_[i];
        // At the target, target - position is the following error.
        at_targets = at_targets && m.at_target;
        arrived = arrived && m.at_target && m.velocity_q16 <= t.rest_q16 &&
                  m.velocity_q16 >= -t.rest_q16 && m.error_q8 <= t.position_q8 &&
                  m.error_q8 >= -t.position_q8;
        if (m.at_target) {
            const std::uint32_t n = still_[i].update(m.counts);
            still_ticks = n < still_ticks ? n : still_ticks;
        } else {
            still_[i].restart(m.counts);
            still_ticks = 0;
        }
    }
    arrived_ticks_ = arrived ? arrived_ticks_ + 1 : 0;
    at_target_ticks_ = at_targets ? at_target_ticks_ + 1 : 0;
    MoveVerdict verdict;
    verdict.in_position = arrived_ticks_ >= ticks_;
    const bool stalled = still_ticks >= stalled_ticks_;
    const bool timed_out = at_target_ticks_ >= timeout_ticks_;
    verdict.done = verdict.in_position || stalled || timed_out;
    verdict.timed_out = timed_out && !verdict.in_position && !stalled;
    return verdict;
}

}  // namespace mitpar::firmware::servo

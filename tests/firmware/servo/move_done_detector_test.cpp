// Move-done detection in counts: the tolerances as configure() converts them (computed by
// hand from the default encoders), then each way a move ends: in position, stalled inside
// the still band, timed out; and the ways it does not.
#include "firmware/servo/move_done_detector.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <limits>

#include "firmware/servo/fixed_point.hpp"

namespace mitpar::firmware::servo {
namespace {

using Pose = std::array<AxisMotion, kPoseAxisCount>;

// Every pose axis's set point at a target of 1000 counts, the axis `off` counts from it
// (a following error of -off) and moving at `velocity_q16`.
Pose at_target(std::int32_t off, std::int32_t velocity_q16 = 0) {
    Pose pose{};
    for (AxisMotion& m : pose) {
        m = {1000 + off, velocity_q16, -off * kPositionOne, true};
    }
    return pose;
}

class MoveDoneDetectorTest : public ::testing::Test {
  protected:
    void SetUp() override {
        config_.ticks = 5;
        config_.stalled_ticks = 50;
        config_.timeout_ticks = 200;
        detector_.configure(config_, default_servo_config());
    }

    // Updates `n` times with `pose`; the verdict of the last update.
    MoveVerdict run(unsigned n, const Pose& pose) {
        MoveVerdict v;
        for (unsigned i = 0; i < n; ++i) {
            v = detector_.update(pose);
        }
        return v;
    }

    MoveDoneConfig config_;
    MoveDoneDetector detector_;
};

TEST_F(MoveDoneDetectorTest, ConvertsTheTolerancesToCountsRoundingDown) {
    // X: 0.003 in x 4000 counts/in x 256 = 3072; 0.02 in/s x 4 counts/tick per in/s x 65536
    // = 5242.88. Z: 0.003 x 4000/pi x 256 = 977.8; 0.02 x 4/pi x 65536 = 1668.9. Tilt:
    // 0.003 rad x 60000/(2 pi) x 256 = 7333.8; 0.02 x 60/(2 pi) x 65536 = 12516.2.
    EXPECT_EQ(detector_.tolerance(0).position_q8, 3072);
    EXPECT_EQ(detector_.tolerance(0).rest_q16, 5242);
    EXPECT_EQ(detector_.tolerance(1).position_q8, 977);
    EXPECT_EQ(detector_.tolerance(1).rest_q16, 1668);
    EXPECT_EQ(detector_.tolerance(2).position_q8, 7333);
    EXPECT_EQ(detector_.tolerance(2).rest_q16, 12516);
}

TEST_F(MoveDoneDetectorTest, IsInPositionAfterTicksAtRestWithinTheTolerance) {
    detector_.restart();
    // 3 counts off on every axis: 768 in Q8, inside even Z's 977; at rest.
    EXPECT_FALSE(run(4, at_target(3)).done);
    const MoveVerdict v = detector_.update(at_target(3));
    EXPECT_TRUE(v.done);
    EXPECT_TRUE(v.in_position);
    EXPECT_FALSE(v.timed_out);
}

TEST_F(MoveDoneDetectorTest, ATickOutsideTheToleranceStartsTheCountAgain) {
    detector_.restart();
    EXPECT_FALSE(run(4, at_target(-3)).done);
    // Z's tolerance is 977/256 = 3.8 counts: 4 counts off is outside.
    EXPECT_FALSE(detector_.update(at_target(4)).done);
    EXPECT_FALSE(run(4, at_target(0)).done);
    EXPECT_TRUE(detector_.update(at_target(0)).in_position);
}

TEST_F(MoveDoneDetectorTest, AnAxisStillMovingIsNotInPosition) {
    detector_.restart();
    // Z's rest limit is 1668 in Q16: 1669 is moving.
    Pose pose = at_target(0);
    pose[1].velocity_q16 = -1669;
    EXPECT_FALSE(run(20, pose).in_position);
    pose[1].velocity_q16 = -1668;
    EXPECT_TRUE(run(5, pose).in_position);
}

TEST_F(MoveDoneDetectorTest, ASetPointStillSlewingIsNeverDone) {
    detector_.restart();
    Pose pose = at_target(0);
    pose[2].at_target = false;
    EXPECT_FALSE(run(config_.timeout_ticks + 10, pose).done);
}

TEST_F(MoveDoneDetectorTest, HeldStillShortOfTheToleranceIsDoneAfterTheStalledTicks) {
    detector_.restart();
    // 10 counts short on every axis, dithering a count: outside the tolerance, inside the
    // 3-count band. The first tick at the target starts the band, the next 50 stay in it.
    MoveVerdict v;
    for (unsigned i = 0; i <= config_.stalled_ticks; ++i) {
        EXPECT_FALSE(v.done) << i;
        v = detector_.update(at_target(-10 + static_cast<std::int32_t>(i % 2), kRateOne / 2));
    }
    EXPECT_TRUE(v.done);
    EXPECT_FALSE(v.in_position);
    EXPECT_FALSE(v.timed_out);
}

TEST_F(MoveDoneDetectorTest, CreepingOutOfTheBandIsDoneOnlyAtTheTimeoutAndFlagged) {
    detector_.restart();
    MoveVerdict v;
    for (unsigned i = 0; i < config_.timeout_ticks; ++i) {
        EXPECT_FALSE(v.done) << i;
        // A count every 10 ticks, 20 counts short and more: never 50 ticks in a 3-count band.
        v = detector_.update(at_target(-20 - static_cast<std::int32_t>(i / 10), kRateOne / 10));
    }
    EXPECT_TRUE(v.done);
    EXPECT_TRUE(v.timed_out);
    EXPECT_FALSE(v.in_position);
}

TEST_F(MoveDoneDetectorTest, ANewMoveForgetsTheTicksOfTheLast) {
    detector_.restart();
    EXPECT_FALSE(run(4, at_target(0)).done);
    detector_.restart();
    EXPECT_FALSE(run(4, at_target(0)).done);
    EXPECT_TRUE(detector_.update(at_target(0)).done);
}

TEST_F(MoveDoneDetectorTest, WorksAcrossTheCounterWrap) {
    detector_.restart();
    Pose pose{};
    for (AxisMotion& m : pose) {
        m = {std::numeric_limits<std::int32_t>::max(), 0, 2 * kPositionOne, true};
    }
    EXPECT_TRUE(run(5, pose).in_position);
    // Dithering a count across the wrap, 40 counts short of the target: stalled.
    detector_.restart();
    MoveVerdict v;
    for (unsigned i = 0; i <= config_.stalled_ticks; ++i) {
        EXPECT_FALSE(v.done) << i;
        for (AxisMotion& m : pose) {
            m.counts = static_cast<std::int32_t>(0x7FFFFFFFu + (i % 2));
            m.error_q8 = (40 - static_cast<std::int32_t>(i % 2)) * kPositionOne;
        }
        v = detector_.update(pose);
    }
    EXPECT_TRUE(v.done);
    EXPECT_FALSE(v.in_position);
}

}  // namespace
}  // namespace mitpar::firmware::servo

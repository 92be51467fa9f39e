// The servo's building blocks on their own: estimator, DAC scaling, PD saturation,
// set-point slew, frozen-encoder counting, supervisor latch, configuration checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "firmware/servo/axis_config.hpp"
#include "firmware/servo/dac_scale.hpp"
#include "firmware/servo/frozen_encoder_detector.hpp"
#include "firmware/servo/pd_law.hpp"
#include "firmware/servo/rate_limiter.hpp"
#include "firmware/servo/safety_supervisor.hpp"
#include "firmware/servo/still_detector.hpp"
#include "firmware/servo/velocity_estimator.hpp"

namespace mitpar::firmware::servo {
namespace {

TEST(VelocityEstimator, TracksAConstantVelocityWithoutLag) {
    VelocityEstimator e;
    e.configure(critically_damped_gains(100.0f, 1000.0f));
    e.reset(1000);
    for (std::int32_t k = 1; k <= 100; ++k) {
        e.update(1000 + 7 * k);
    }
    EXPECT_NEAR(e.velocity(), 7.0f, 1e-3f);
    EXPECT_NEAR(e.position_offset(), 0.0f, 1e-3f);
}

TEST(VelocityEstimator, AveragesAFractionalVelocityFromWholeCounts) {
    VelocityEstimator e;
    e.configure(critically_damped_gains(50.0f, 1000.0f));
    e.reset(0);
    float worst = 0.0f;
    for (int k = 1; k <= 2000; ++k) {
        e.update(static_cast<std::int32_t>(std::floor(0.25 * k)));  // 1 count every 4 ticks
        if (k > 500) {
            worst = std::max(worst, std::abs(e.velocity() - 0.25f));
        }
    }
    EXPECT_LT(worst, 0.1f);
}

TEST(VelocityEstimator, CrossesTheCounterWrap) {
    VelocityEstimator e;
    e.configure(critically_damped_gains(100.0f, 1000.0f));
    const std::int32_t start = std::numeric_limits<std::int32_t>::max() - 200;
    e.reset(start);
    for (std::uint32_t k = 1; k <= 100; ++k) {
        e.update(static_cast<std::int32_t>(static_cast<std::uint32_t>(start) + 5u * k));
    }
    EXPECT_NEAR(e.velocity(), 5.0f, 1e-3f);
}

TEST(DacScale, MapsPlusMinusTenVoltsOnTwelveBits) {
    DacScale s;
    ASSERT_EQ(dac_scale_for({-10.0f, 10.0f, 12}, s), hal::Status::kOk);
    EXPECT_EQ(s.to_counts(0.0f), 0);
    EXPECT_EQ(s.to_counts(5.0f), 1024);
    EXPECT_EQ(s.to_counts(-5.0f), -1024);
    EXPECT_EQ(s.to_counts(10.0f), 2047);
    EXPECT_EQ(s.to_counts(-10.0f), -2048);
    EXPECT_EQ(s.to_counts(25.0f), 2047);
    EXPECT_EQ(s.to_counts(-25.0f), -2048);
    EXPECT_NEAR(s.to_volts(1024), 5.0f, 1e-6f);
}

TEST(DacScale, RefusesAUnipolarRangeWhereZeroCountsIsNotZeroVolts) {
    DacScale s;
    EXPECT_EQ(dac_scale_for({0.0f, 10.0f, 12}, s), hal::Status::kInvalidArgument);
    EXPECT_EQ(dac_scale_for({-10.0f, 10.0f, 0}, s), hal::Status::kInvalidArgument);
}

TEST(PdLaw, SaturatesAtTheAxisLimit) {
    AxisConfig axis = default_servo_config().axes[0];
    axis.limits.dac_volts = 6.0f;
    const PdCoefficients c = pd_coefficients(axis, 1000.0f);
    EXPECT_NEAR(c.kp, axis.gains.kp / axis.counts_per_unit, 1e-9f);
    EXPECT_NEAR(pd_volts(c, 10.0f, 0.0f, 0.0f), 10.0f * c.kp, 1e-6f);
    // The D term: the set point's rate weighted, the estimated velocity in full.
    EXPECT_NEAR(pd_volts(c, 0.0f, 2.0f, 0.0f), c.kd * axis.gains.rate_weight * 2.0f, 1e-6f);
    EXPECT_NEAR(pd_volts(c, 0.0f, 0.0f, 2.0f), -c.kd * 2.0f, 1e-6f);
    EXPECT_EQ(pd_volts(c, 1.0e6f, 0.0f, 0.0f), 6.0f);
    EXPECT_EQ(pd_volts(c, 0.0f, 0.0f, 1.0e6f), -6.0f);
    EXPECT_EQ(pd_volts(c, std::nanf(""), 0.0f, 0.0f), 0.0f);
}

TEST(RateLimiter, SlewsBothWaysAndStopsOnTheTarget) {
    RateLimiter r;
    r.configure(3.0f);
    r.reset(10.0f);
    r.set_target(20.0f);
    EXPECT_EQ(r.step(), 13.0f);
    EXPECT_EQ(r.rate(), 3.0f);
    r.step();
    r.step();
    EXPECT_EQ(r.step(), 20.0f);
    EXPECT_EQ(r.rate(), 1.0f);
    EXPECT_TRUE(r.at_target());
    r.set_target(15.0f);
    EXPECT_EQ(r.step(), 17.0f);
    EXPECT_EQ(r.rate(), -3.0f);
}

TEST(FrozenEncoderDetector, CountsOnlyUnchangedReadingsUnderLargeDrive) {
    FrozenEncoderDetector d;
    d.configure({3.0f, 3});
    d.reset(100);
    d.note_drive(1.0f);  // small drive: an axis at rest may sit still
    EXPECT_FALSE(d.update(100));
    EXPECT_EQ(d.frozen_ticks(), 0);
    d.note_drive(-4.0f);
    EXPECT_FALSE(d.update(100));
    d.note_drive(-4.0f);
    EXPECT_FALSE(d.update(101));  // it moved: start again
    EXPECT_EQ(d.frozen_ticks(), 0);
    for (int i = 0; i < 2; ++i) {
        d.note_drive(5.0f);
        EXPECT_FALSE(d.update(101));
    }
    d.note_drive(5.0f);
    EXPECT_TRUE(d.update(101));
}

TEST(SafetySupervisor, FirstTripWinsAndLatchesUntilReset) {
    SafetySupervisor s(10'000);
    s.arm(0);
    s.note_heartbeat(1, 5'000);
    s.check(14'999, 15);
    EXPECT_FALSE(s.tripped());
    s.note_overload();
    s.check(16'000, 16);
    s.trip(TripCause::kFollowingError, 2, hal::Status::kOk, 17);
    EXPECT_EQ(s.trip_record().cause, TripCause::kForceOverload);
    EXPECT_EQ(s.trip_record().tick, 16u);
    s.reset();
    EXPECT_FALSE(s.tripped());
    s.check(17'000, 17);
    EXPECT_FALSE(s.tripped()) << "reset clears the overload notice; disarmed after a trip";
}

TEST(SafetySupervisor, HeartbeatTimesOutExactlyAtTheTimeout) {
    SafetySupervisor s(10'000);
    s.note_heartbeat(1, 0);
    s.arm(0);
    s.note_heartbeat(2, 1'000);
    s.note_heartbeat(2, 8'000);  // the same counter again is no beat
    s.check(10'999, 10);
    EXPECT_FALSE(s.tripped());
    s.check(11'000, 11);
    EXPECT_EQ(s.trip_record().cause, TripCause::kHeartbeatLost);
}

TEST(SafetySupervisor, ABeatStampedInTheFutureBuysOneTimeoutAtMost) {
    SafetySupervisor s(10'000);
    s.arm(0);
    s.note_heartbeat(1, 1'000'000);  // a clock far ahead of the servo's
    s.check(2'000, 2);
    EXPECT_FALSE(s.tripped());
    s.check(12'000, 12);
    EXPECT_EQ(s.trip_record().cause, TripCause::kHeartbeatLost);
}

TEST(ServoConfig, DefaultsFollowTheThesis) {
    const ServoConfig c = default_servo_config();
    EXPECT_EQ(validate(c), hal::Status::kOk);
    const float pi = 3.14159265f;
    EXPECT_FLOAT_EQ(c.axes[0].counts_per_unit, 4000.0f);              // X: 1 in lead
    EXPECT_FLOAT_EQ(c.axes[1].counts_per_unit, 4000.0f);              // Y: 1 in lead
    EXPECT_FLOAT_EQ(c.axes[2].counts_per_unit, 4000.0f / pi);         // Z: 1 in pitch diameter
    EXPECT_FLOAT_EQ(c.axes[3].counts_per_unit, 4000.0f / (2 * pi));   // Spin: direct
    EXPECT_FLOAT_EQ(c.axes[4].counts_per_unit, 40000.0f / (2 * pi));  // Pan: 10:1
    EXPECT_FLOAT_EQ(c.axes[5].counts_per_unit, 60000.0f / (2 * pi));  // Tilt: 60,000/rev
    // ~0.0001 rad per Tilt count, as the thesis says.
    EXPECT_NEAR(1.0f / c.axes[5].counts_per_unit, 0.0001f, 0.000005f);
    EXPECT_LE(c.tick_period_us, 1000u);
}

TEST(ServoConfig, RefusesASlowTickAndAnUnreachableFrozenThreshold) {
    ServoConfig c = default_servo_config();
    c.tick_period_us = 2000;  // 500 Hz: below the 1 kHz
    EXPECT_EQ(validate(c), hal::Status::kInvalidArgument);
    c = default_servo_config();
    c.axes[0].frozen.drive_volts = 12.0f;  // above the saturation: could never trip
    EXPECT_EQ(validate(c), hal::Status::kInvalidArgument);
}

}  // namespace
}  // namespace mitpar::firmware::servo

namespace mitpar::firmware::servo {
namespace {

TEST(StillDetector, CountsTicksInsideTheBandAndRestartsOutsideIt) {
    StillDetector still;
    still.configure(3.0f);
    still.restart(10.0f);
    // A count of dither either way stays inside a 3-count band: the ticks add up.
    const float dither[] = {10.0f, 11.0f, 10.0f, 9.0f, 10.0f, 11.0f};
    std::uint32_t ticks = 0;
    for (const float p : dither) {
        ticks = still.update(p);
    }
    EXPECT_EQ(ticks, 6u);
    // Creeping one way leaves the band (9 .. 12.5 is wider than 3): start over from there.
    EXPECT_EQ(still.update(12.5f), 0u);
    EXPECT_EQ(still.update(12.5f), 1u);
    EXPECT_EQ(still.update(13.0f), 2u);
    still.restart(0.0f);
    EXPECT_EQ(still.update(0.0f), 1u);
}

}  // namespace
}  // namespace mitpar::firmware::servo

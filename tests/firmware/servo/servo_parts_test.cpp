// The servo's building blocks on their own: the fixed-point helpers, estimator, DAC
// scaling, the PD law in DAC counts, set-point slew, frozen-encoder counting, supervisor
// latch, configuration checks, the still band. Integer expectations are computed by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "firmware/servo/axis_config.hpp"
#include "firmware/servo/dac_scale.hpp"
#include "firmware/servo/fixed_point.hpp"
#include "firmware/servo/frozen_encoder_detector.hpp"
#include "firmware/servo/pd_law.hpp"
#include "firmware/servo/rate_limiter.hpp"
#include "firmware/servo/safety_supervisor.hpp"
#include "firmware/servo/still_detector.hpp"
#include "firmware/servo/velocity_estimator.hpp"

namespace mitpar::firmware::servo {
namespace {

constexpr std::int32_t kInt32Max = std::numeric_limits<std::int32_t>::max();
constexpr std::int32_t kInt32Min = std::numeric_limits<std::int32_t>::min();

TEST(FixedPoint, MultipliesRoundingToNearestAndSaturates) {
    EXPECT_EQ(mul_fraction_q16(kGainOne / 2, 7), 4);    // 3.5 rounds up
    EXPECT_EQ(mul_fraction_q16(kGainOne / 2, -7), -3);  // -3.5 rounds up too
    EXPECT_EQ(mul_fraction_q16(kGainOne / 4, 1000), 250);
    EXPECT_EQ(mul_fraction_q16(kGainOne, kInt32Max), kInt32Max);
    EXPECT_EQ(mul_fraction_q16(-kGainOne, kInt32Max), -kInt32Max);
    EXPECT_EQ(mul_fraction_q16(-kGainOne, kInt32Min + 1), kInt32Max);
    EXPECT_EQ(saturate(std::int64_t{1} << 40, -5, 5), 5);
    EXPECT_EQ(saturate(-(std::int64_t{1} << 40), -5, 5), -5);
    EXPECT_EQ(saturate(-4, -5, 5), -4);
    EXPECT_EQ(saturate(kInt32Min, -5, 5), -5);
    EXPECT_EQ(to_position_q8(kInt32Min), std::int64_t{kInt32Min} * 256);
    EXPECT_EQ(round_to_int32(2.5f), 3);
    EXPECT_EQ(round_to_int32(-2.5f), -3);
    EXPECT_EQ(round_to_int32(1.0e20f), kInt32Max);
    EXPECT_EQ(round_to_int32(-1.0e20f), kInt32Min);
    EXPECT_EQ(round_to_int32(std::nanf("")), 0);
}

TEST(VelocityEstimator, TakesItsFirstStepsAsComputedByHand) {
    // alpha 3/4, beta 1/4: alpha - 1 = -16384 and beta = 16384 in Q16.
    VelocityEstimator e;
    e.configure({0.75f, 0.25f});
    e.reset(100);
    // Moved 4 counts, predicted 0: residual 4, velocity 1/4 of it, offset -1/4 of it.
    e.update(104);
    EXPECT_EQ(e.velocity_q16(), 1 * kRateOne);
    EXPECT_EQ(e.position_offset_q16(), -1 * kRateOne);
    // Moved 4 again, predicted -1 + 1 = 0: the same residual.
    e.update(108);
    EXPECT_EQ(e.velocity_q16(), 2 * kRateOne);
    EXPECT_EQ(e.position_offset_q16(), -1 * kRateOne);
    // Moved 1, predicted -1 + 2 = 1: no residual; the velocity stays, the offset is 0.
    e.update(109);
    EXPECT_EQ(e.velocity_q16(), 2 * kRateOne);
    EXPECT_EQ(e.position_offset_q16(), 0);
    // Moved 1, predicted 2: residual -1, velocity 2 - 1/4, offset +1/4.
    e.update(110);
    EXPECT_EQ(e.velocity_q16(), 2 * kRateOne - kRateOne / 4);
    EXPECT_EQ(e.position_offset_q16(), kRateOne / 4);
}

TEST(VelocityEstimator, TracksAConstantVelocityWithoutLag) {
    VelocityEstimator e;
    e.configure(critically_damped_gains(100.0f, 1000.0f));
    e.reset(1000);
    for (std::int32_t k = 1; k <= 100; ++k) {
        e.update(1000 + 7 * k);
    }
    EXPECT_NEAR(e.velocity_q16(), 7 * kRateOne, 4);
    EXPECT_NEAR(e.position_offset_q16(), 0, 4);
    EXPECT_NEAR(e.velocity(), 7.0f, 1e-4f);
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
    const std::int32_t start = kInt32Max - 200;
    e.reset(start);
    for (std::uint32_t k = 1; k <= 100; ++k) {
        e.update(static_cast<std::int32_t>(static_cast<std::uint32_t>(start) + 5u * k));
    }
    EXPECT_NEAR(e.velocity(), 5.0f, 1e-4f);
}

TEST(VelocityEstimator, SaturatesAReadingThatJumpsFurtherThanAnyMotorTurns) {
    // Half the counter's range every tick, either way, with the stiffest gains: the state
    // stays at its bound (UBSan would catch a 32-bit overflow on the way).
    VelocityEstimator e;
    e.configure({1.0f, 1.0f});
    e.reset(0);
    for (int k = 1; k <= 100; ++k) {
        e.update(k % 2 == 0 ? 0 : kInt32Min);
        EXPECT_LE(std::abs(e.velocity_q16()), VelocityEstimator::kMaxStateQ16);
        EXPECT_LE(std::abs(e.position_offset_q16()), VelocityEstimator::kMaxStateQ16);
    }
    e.reset(0);
    for (int k = 1; k <= 100; ++k) {
        e.update(static_cast<std::int32_t>(static_cast<std::uint32_t>(k) * 0x40000000u));
    }
    EXPECT_EQ(e.velocity_q16(), VelocityEstimator::kMaxStateQ16)
        << "a steady 2^30 counts a tick reads as the bound, 4096 counts a tick";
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

DacScale twelve_bit_dac() {
    DacScale s;
    EXPECT_EQ(dac_scale_for({-10.0f, 10.0f, 12}, s), hal::Status::kOk);
    return s;
}

TEST(PdLaw, FoldsTheGainsWithTheDacsCountsPerVolt) {
    // X: 400 V/in and 3.4 V/(in/s) at 4000 counts/in, 1 kHz, 204.8 DAC counts/V.
    const AxisConfig x = default_servo_config().axes[0];
    PdCoefficients c{};
    ASSERT_EQ(pd_coefficients(x, 1000.0f, twelve_bit_dac(), c), hal::Status::kOk);
    // Q16 of 0.1 V/count x 204.8 = 20.48 DAC counts per count (1342177.28), of 0.85
    // V/(count/tick) x 204.8 = 174.08 (11408506.9), and half that: the rate weight 0.5. The
    // larger two are products of floats, good to a count or two in Q16.
    EXPECT_EQ(c.kp_q16, 1342177);
    EXPECT_NEAR(c.kd_q16, 11408507, 2);
    EXPECT_NEAR(c.k_rate_q16, 5704253, 2);
    EXPECT_EQ(c.max_counts, 2047);  // 10 V is the converter's limit
    EXPECT_EQ(c.min_counts, -2048);
}

TEST(PdLaw, GivesDacCountsAsComputedByHandAndSaturatesAtTheAxisLimit) {
    AxisConfig x = default_servo_config().axes[0];
    x.limits.dac_volts = 6.0f;
    PdCoefficients c{};
    ASSERT_EQ(pd_coefficients(x, 1000.0f, twelve_bit_dac(), c), hal::Status::kOk);
    EXPECT_EQ(c.max_counts, 1229);  // 6 V x 204.8 = 1228.8
    EXPECT_EQ(c.min_counts, -1229);
    const std::int32_t count = kPositionOne;
    EXPECT_EQ(pd_counts(c, 10 * count, 0, 0), 205);  // 204.8
    EXPECT_EQ(pd_counts(c, -10 * count, 0, 0), -205);
    EXPECT_EQ(pd_counts(c, count / 2, 0, 0), 10);  // 10.24
    // The D term: the set point's rate weighted, the estimated velocity in full.
    EXPECT_EQ(pd_counts(c, 0, 2 * count, 0), 174);                     // 2 x 87.04
    EXPECT_EQ(pd_counts(c, 0, 0, 2 * kRateOne), -348);                 // -2 x 174.08
    EXPECT_EQ(pd_counts(c, 0, 0, kRateOne / 4), -44);                  // -43.52
    EXPECT_EQ(pd_counts(c, 10 * count, 2 * count, 2 * kRateOne), 31);  // 204.8 + 174.08 - 348.16
    EXPECT_EQ(pd_counts(c, 1000 * count, 0, 0), 1229);
    EXPECT_EQ(pd_counts(c, 0, 0, 100 * kRateOne), -1229);
}

TEST(PdLaw, AgreesWithTheLawInVoltsToACount) {
    const ServoConfig config = default_servo_config();
    const DacScale dac = twelve_bit_dac();
    for (const AxisConfig& axis : config.axes) {
        PdCoefficients c{};
        ASSERT_EQ(pd_coefficients(axis, 1000.0f, dac, c), hal::Status::kOk);
        const double kp = axis.gains.kp / axis.counts_per_unit;
        const double kd = axis.gains.kd * 1000.0 / axis.counts_per_unit;
        for (const double error : {-37.5, -3.25, 0.0, 0.5, 2.0, 41.75}) {
            for (const double rate : {-2.5, 0.0, 0.75}) {
                for (const double velocity : {-1.5, 0.0, 0.125, 3.0}) {
                    const double volts =
                        kp * error + kd * (axis.gains.rate_weight * rate - velocity);
                    const double clamped = std::clamp(volts, -10.0, 10.0) * 204.8;
                    const double expected = std::clamp(std::round(clamped), -2048.0, 2047.0);
                    const std::int16_t got =
                        pd_counts(c, static_cast<std::int32_t>(error * kPositionOne),
                                  static_cast<std::int32_t>(rate * kPositionOne),
                                  static_cast<std::int32_t>(velocity * kRateOne));
                    EXPECT_NEAR(got, expected, 1.0)
                        << axis.unit << " " << error << " " << rate << " " << velocity;
                }
            }
        }
    }
}

TEST(PdLaw, DoesNotOverflowAtTheLargestErrorRateAndVelocityWithTheLargestGains) {
    const PdCoefficients c{kInt32Max, kInt32Max, kInt32Max, -2048, 2047};
    EXPECT_EQ(pd_counts(c, kMaxLawErrorQ8, kMaxLawRateQ8, -kMaxLawVelocityQ16), 2047);
    EXPECT_EQ(pd_counts(c, -kMaxLawErrorQ8, -kMaxLawRateQ8, kMaxLawVelocityQ16), -2048);
    EXPECT_EQ(pd_counts(c, kMaxLawErrorQ8, -kMaxLawRateQ8, kMaxLawVelocityQ16), 2047)
        << "the error's 2^61 outweighs the rest: the sum decides, not a wrapped part";
    EXPECT_EQ(pd_counts(c, -kMaxLawErrorQ8 / 4, kMaxLawRateQ8, kMaxLawVelocityQ16), -2048);
    // Just inside and outside the upper word's test: 2^31 counts either side of zero.
    const PdCoefficients unit{kGainOne, 0, 0, -2048, 2047};
    EXPECT_EQ(pd_counts(unit, kMaxLawErrorQ8, 0, 0), 2047);
    EXPECT_EQ(pd_counts(unit, -kMaxLawErrorQ8, 0, 0), -2048);
    EXPECT_EQ(pd_counts(unit, -3 * kPositionOne, 0, 0), -3);
}

TEST(PdLaw, RefusesAGainBeyondQ16) {
    AxisConfig x = default_servo_config().axes[0];
    x.gains.kp = 1.0e6f;  // 51,200 DAC counts per count
    PdCoefficients c{};
    EXPECT_EQ(pd_coefficients(x, 1000.0f, twelve_bit_dac(), c), hal::Status::kInvalidArgument);
}

TEST(RateLimiter, SlewsBothWaysAndStopsOnTheTarget) {
    constexpr std::int32_t count = kPositionOne;
    RateLimiter r;
    r.configure(3 * count);
    r.reset();
    EXPECT_TRUE(r.at_target());
    r.set_remaining(10 * count);
    EXPECT_EQ(r.step(), 3 * count);
    EXPECT_EQ(r.rate_q8(), 3 * count);
    EXPECT_EQ(r.remaining_q8(), 7 * count);
    r.step();
    r.step();
    EXPECT_EQ(r.step(), 1 * count);
    EXPECT_EQ(r.rate_q8(), 1 * count);
    EXPECT_TRUE(r.at_target());
    EXPECT_EQ(r.step(), 0);
    r.set_remaining(-5 * count);
    EXPECT_EQ(r.step(), -3 * count);
    EXPECT_EQ(r.rate_q8(), -3 * count);
    EXPECT_EQ(r.remaining_q8(), -2 * count);
}

TEST(RateLimiter, SlewsInFractionsOfACount) {
    // Spin at 1 rad/s: 0.6366 count a tick, 163/256 in Q8.
    RateLimiter r;
    r.configure(163);
    r.reset();
    r.set_remaining(kPositionOne);
    EXPECT_EQ(r.step(), 163);
    EXPECT_FALSE(r.at_target());
    EXPECT_EQ(r.step(), 93);
    EXPECT_TRUE(r.at_target());
}

TEST(RateLimiter, SlewsTheLargestSpanAtTheLargestStep) {
    RateLimiter r;
    r.configure(kMaxLawRateQ8);
    r.reset();
    r.set_remaining(-kMaxSlewQ8);
    std::int64_t moved = 0;
    for (int i = 0; i < 10 && !r.at_target(); ++i) {
        EXPECT_EQ(r.step(), -kMaxLawRateQ8);
        moved += r.rate_q8();
    }
    EXPECT_TRUE(r.at_target());
    EXPECT_EQ(moved, -std::int64_t{kMaxSlewQ8});
}

TEST(FrozenEncoderDetector, TakesTheThresholdInDacCounts) {
    const DacScale dac = twelve_bit_dac();
    std::int16_t counts = 0;
    ASSERT_EQ(frozen_drive_counts({3.0f, 25}, dac, 2047, counts), hal::Status::kOk);
    EXPECT_EQ(counts, 615);  // 3 V is 614.4 counts: 615 is the first at or above it
    ASSERT_EQ(frozen_drive_counts({5.0f, 25}, dac, 2047, counts), hal::Status::kOk);
    EXPECT_EQ(counts, 1024);  // exactly 5 V
    ASSERT_EQ(frozen_drive_counts({9.9f, 25}, dac, 2047, counts), hal::Status::kOk);
    EXPECT_EQ(counts, 2028);
    EXPECT_EQ(frozen_drive_counts({10.0f, 25}, dac, 2047, counts), hal::Status::kInvalidArgument)
        << "2048 counts: beyond the saturation, it could never be reached";
    EXPECT_EQ(frozen_drive_counts({6.0f, 25}, dac, 1229, counts), hal::Status::kOk);
    EXPECT_EQ(frozen_drive_counts({6.1f, 25}, dac, 1229, counts), hal::Status::kInvalidArgument);
}

TEST(FrozenEncoderDetector, CountsOnlyUnchangedReadingsUnderLargeDrive) {
    FrozenEncoderDetector d;
    d.configure(615, 3);
    d.reset(100);
    d.note_drive(614);  // small drive: an axis at rest may sit still
    EXPECT_FALSE(d.update(100));
    EXPECT_EQ(d.frozen_ticks(), 0);
    d.note_drive(-615);
    EXPECT_FALSE(d.update(100));
    d.note_drive(-800);
    EXPECT_FALSE(d.update(101));  // it moved: start again
    EXPECT_EQ(d.frozen_ticks(), 0);
    for (int i = 0; i < 2; ++i) {
        d.note_drive(1000);
        EXPECT_FALSE(d.update(101));
    }
    d.note_drive(615);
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
    still.configure(3);
    still.restart(10);
    // A count of dither either way stays inside a 3-count band: the ticks add up.
    const std::int32_t dither[] = {10, 11, 10, 9, 10, 11, 12};
    std::uint32_t ticks = 0;
    for (const std::int32_t p : dither) {
        ticks = still.update(p);
    }
    EXPECT_EQ(ticks, 7u);
    // Creeping one way leaves the band (9 .. 13 spreads 4): start over from there.
    EXPECT_EQ(still.update(13), 0u);
    EXPECT_EQ(still.update(13), 1u);
    EXPECT_EQ(still.update(14), 2u);
    still.restart(0);
    EXPECT_EQ(still.update(0), 1u);
}

TEST(StillDetector, CrossesTheCounterWrapAndAJumpAcrossTheCounter) {
    StillDetector still;
    still.configure(3);
    still.restart(kInt32Max - 1);
    EXPECT_EQ(still.update(kInt32Max), 1u);
    EXPECT_EQ(still.update(kInt32Min), 2u);  // one count on from kInt32Max
    EXPECT_EQ(still.update(kInt32Min + 1), 3u);
    EXPECT_EQ(still.update(kInt32Min + 2), 0u) << "kInt32Max - 1 .. kInt32Min + 2 spreads 4";
    still.restart(kInt32Min);
    EXPECT_EQ(still.update(kInt32Max), 1u);  // one count back
    EXPECT_EQ(still.update(0), 0u);
}

}  // namespace
}  // namespace mitpar::firmware::servo

// The servo watchdog in simulated time: each fault turns the amplifiers off and every
// axis DAC to 0 counts within 2 ticks (asserted as exact tick numbers from the writes
// the fake devices recorded), and the trip latches until an explicit reset.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "tests/firmware/servo/servo_rig.hpp"

namespace mitpar::firmware::servo::testing {
namespace {

constexpr unsigned kX = 0;
constexpr unsigned kPan = 4;
constexpr std::uint32_t kMaxTripLatency = 2;  // ticks, the bound

class ServoSafetyTest : public ::testing::Test {
  protected:
    void SetUp() override {
        ASSERT_EQ(rig_.controller().init(), hal::Status::kOk);
        rig_.run(10);
        ASSERT_EQ(rig_.enable(), hal::Status::kOk);
        rig_.run(100);
        ASSERT_EQ(rig_.controller().state(), ServoState::kRunning);
    }

    void move_x(float to) {
        AxisPositions target{};
        target[kX] = to;
        ASSERT_EQ(rig_.controller().set_target(target, 1), hal::Status::kOk);
    }

    // The safe state was commanded on `tick` and not before, `tick` is within the
    // bound of when the fault became detectable, and nothing has driven since.
    void expect_safe_from(std::uint32_t tick, std::uint32_t detectable) {
        EXPECT_LE(tick - detectable, kMaxTripLatency);
        EXPECT_EQ(rig_.first_amplifiers_off_tick(), std::optional<std::uint32_t>(tick));
        for (unsigned axis = 0; axis < kAxisCount; ++axis) {
            EXPECT_TRUE(rig_.dac_zeroed_on(axis, tick)) << hal::name_of(hal::axis_at(axis));
            EXPECT_FALSE(rig_.dac_driven_since(axis, tick)) << hal::name_of(hal::axis_at(axis));
            EXPECT_FALSE(rig_.amplifier_on(axis));
        }
        EXPECT_EQ(rig_.controller().state(), ServoState::kTripped);
        EXPECT_EQ(rig_.controller().status().amplifiers, AmplifierState::kOff);
        EXPECT_EQ(rig_.controller().trip().tick, tick);
    }

    // Runs until the controller trips (at most `limit` ticks); returns the trip tick.
    std::uint32_t run_until_trip(unsigned limit) {
        for (unsigned i = 0; i < limit && rig_.controller().state() != ServoState::kTripped; ++i) {
            rig_.tick();
        }
        return rig_.controller().trip().tick;
    }

    ServoRig rig_;
};

TEST_F(ServoSafetyTest, StalledLearnerHeartbeatTurnsTheAmplifiersOff) {
    // The learner beats every 5 ticks; its last beat is on the last tick of this run.
    while (rig_.controller().tick_count() % 5 != 0) {
        rig_.tick();
    }
    const std::uint32_t last_beat = rig_.controller().tick_count();
    rig_.beat_every(0);
    const std::uint32_t timeout_ticks = static_cast<std::uint32_t>(
        rig_.config().heartbeat_timeout_us / rig_.config().tick_period_us);
    rig_.run(timeout_ticks - 1);
    EXPECT_EQ(rig_.controller().state(), ServoState::kRunning) << "tripped early";
    const std::uint32_t trip = run_until_trip(10);
    EXPECT_EQ(trip, last_beat + timeout_ticks);
    expect_safe_from(trip, last_beat + timeout_ticks);
    EXPECT_EQ(rig_.controller().trip().cause, TripCause::kHeartbeatLost);
}

TEST_F(ServoSafetyTest, ARepeatedHeartbeatCounterIsAStalledLearner) {
    while (rig_.controller().tick_count() % 5 != 0) {
        rig_.tick();
    }
    const std::uint32_t last_change = rig_.controller().tick_count();
    rig_.freeze_heartbeat_counter();
    const std::uint32_t timeout_ticks = static_cast<std::uint32_t>(
        rig_.config().heartbeat_timeout_us / rig_.config().tick_period_us);
    const std::uint32_t trip = run_until_trip(timeout_ticks + 10);
    EXPECT_EQ(trip, last_change + timeout_ticks);
    expect_safe_from(trip, last_change + timeout_ticks);
    EXPECT_EQ(rig_.controller().trip().cause, TripCause::kHeartbeatLost);
}

TEST_F(ServoSafetyTest, ForceOverloadTurnsTheAmplifiersOff) {
    move_x(0.3f);
    rig_.run(40);
    const std::uint32_t noted = rig_.controller().tick_count();
    rig_.controller().note_overload();
    const std::uint32_t trip = run_until_trip(10);
    EXPECT_EQ(trip, noted + 1);
    expect_safe_from(trip, noted);
    EXPECT_EQ(rig_.controller().trip().cause, TripCause::kForceOverload);
}

TEST_F(ServoSafetyTest, FrozenEncoderTurnsTheAmplifiersOff) {
    move_x(0.5f);
    rig_.run(50);  // mid-ramp
    rig_.freeze_encoder(kX);
    const std::uint32_t frozen_from = rig_.controller().tick_count();
    const std::uint32_t trip = run_until_trip(200);

    // From the recorded drives: the first tick after the freeze whose drive reached the
    // threshold; from then on the detector needs `ticks` unchanged readings.
    const FrozenEncoderLimit limit = rig_.config().axes[kX].frozen;
    std::optional<std::uint32_t> large_from;
    for (const DacWrite& w : rig_.dac_of(kX).log) {
        if (w.channel != rig_.dac_channel(kX) || w.tick <= frozen_from) {
            continue;
        }
        if (std::abs(FakeDac::volts(w.counts)) >= limit.drive_volts) {
            large_from = large_from ? large_from : w.tick;
        } else if (w.counts != 0) {
            large_from.reset();
        }
    }
    ASSERT_TRUE(large_from.has_value());
    const std::uint32_t detectable = *large_from + limit.ticks;
    EXPECT_EQ(trip, detectable);
    expect_safe_from(trip, detectable);
    EXPECT_EQ(rig_.controller().trip().cause, TripCause::kFrozenEncoder);
    EXPECT_EQ(rig_.controller().trip().axis, kX);
}

TEST_F(ServoSafetyTest, FollowingErrorTurnsTheAmplifiersOff) {
    // An axis too weak for its rate limit (a two-hundredth of the nominal amplifier: 4 in/s²
    // at full drive): it moves, so its encoder changes, but it falls ever further behind.
    const AxisConfig& x = rig_.config().axes[kX];
    rig_.set_plant(kX,
                   AxisPlant(kPlantAccelPerVolt / 200.0f, kPlantViscousPerS, x.counts_per_unit));
    rig_.run(20);
    move_x(0.9f);
    // Independently of the controller: the known ramp minus what the encoder will read.
    const float step = x.limits.max_rate * x.counts_per_unit /
                       (1.0e6f / static_cast<float>(rig_.config().tick_period_us));
    const float limit = x.limits.following_error * x.counts_per_unit;
    const float start = rig_.controller().status().axes[kX].set_point * x.counts_per_unit;
    std::uint32_t detectable = 0;
    for (unsigned n = 1; n < 1000 && rig_.controller().state() == ServoState::kRunning; ++n) {
        const float set_point = std::round(start) + static_cast<float>(n) * step;
        if (detectable == 0 && set_point - static_cast<float>(rig_.plant(kX).counts()) > limit) {
            detectable = rig_.controller().tick_count() + 1;
        }
        rig_.tick();
    }
    ASSERT_NE(detectable, 0u);
    const std::uint32_t trip = rig_.controller().trip().tick;
    EXPECT_EQ(trip, detectable);
    expect_safe_from(trip, detectable);
    EXPECT_EQ(rig_.controller().trip().cause, TripCause::kFollowingError);
    EXPECT_EQ(rig_.controller().trip().axis, kX);
}

TEST_F(ServoSafetyTest, ACounterThatJumpsHalfItsRangeTripsWithoutOverflow) {
    // The worst reading the 32-bit counter can give: half its range from the last, which
    // the tick's 32-bit sums saturate (UBSan would catch an overflow) and still trip on.
    move_x(0.3f);
    rig_.run(40);
    const std::int32_t counts = rig_.plant(kX).counts();
    rig_.force_encoder(kX,
                       static_cast<std::int32_t>(static_cast<std::uint32_t>(counts) + 0x80000000u));
    const std::uint32_t jumped = rig_.controller().tick_count() + 1;
    const std::uint32_t trip = run_until_trip(10);
    EXPECT_EQ(trip, jumped);
    expect_safe_from(trip, jumped);
    EXPECT_EQ(rig_.controller().trip().cause, TripCause::kFollowingError);
    EXPECT_EQ(rig_.controller().trip().axis, kX);
    // The error shows as far as the tick keeps it: 2^21 counts, about 524 in.
    const float error = rig_.controller().status().axes[kX].following_error;
    EXPECT_NEAR(std::abs(error), 2097152.0f / rig_.config().axes[kX].counts_per_unit, 1.0f);
    rig_.run(20);  // tripped, still reading the jumped counter
    EXPECT_EQ(rig_.controller().state(), ServoState::kTripped);
}

TEST_F(ServoSafetyTest, EncoderBusErrorTurnsTheAmplifiersOff) {
    rig_.fault_encoder(kPan, hal::Status::kBusError);
    const std::uint32_t faulted = rig_.controller().tick_count() + 1;
    const std::uint32_t trip = run_until_trip(10);
    EXPECT_EQ(trip, faulted);
    expect_safe_from(trip, faulted);
    EXPECT_EQ(rig_.controller().trip().cause, TripCause::kHalError);
    EXPECT_EQ(rig_.controller().trip().axis, kPan);
    EXPECT_EQ(rig_.controller().trip().hal_status, hal::Status::kBusError);
}

TEST_F(ServoSafetyTest, EncoderTimeoutTurnsTheAmplifiersOff) {
    rig_.fault_encoder(kX, hal::Status::kTimeout);
    const std::uint32_t faulted = rig_.controller().tick_count() + 1;
    EXPECT_EQ(run_until_trip(10), faulted);
    expect_safe_from(faulted, faulted);
    EXPECT_EQ(rig_.controller().trip().hal_status, hal::Status::kTimeout);
}

TEST_F(ServoSafetyTest, DacBusErrorTurnsTheAmplifiersOffAndKeepsRetryingTheSafeState) {
    rig_.dt1406().fault = hal::Status::kBusError;
    const std::uint32_t faulted = rig_.controller().tick_count() + 1;
    EXPECT_EQ(run_until_trip(10), faulted);
    EXPECT_EQ(rig_.first_amplifiers_off_tick(), std::optional<std::uint32_t>(faulted));
    EXPECT_EQ(rig_.controller().trip().cause, TripCause::kHalError);
    EXPECT_EQ(rig_.controller().trip().hal_status, hal::Status::kBusError);
    // The DT1406 axes could not be zeroed: the safe state is re-sent every tick until
    // it takes.
    rig_.run(3);
    rig_.dt1406().fault = hal::Status::kOk;
    rig_.run(1);
    const std::uint32_t cleared = rig_.controller().tick_count();
    for (unsigned axis = 0; axis < kAxisCount; ++axis) {
        const bool on_dt1406 = rig_.on_eight_channel_dac(axis);
        EXPECT_TRUE(rig_.dac_zeroed_on(axis, on_dt1406 ? cleared : faulted)) << axis;
        EXPECT_FALSE(rig_.dac_driven_since(axis, faulted)) << axis;
    }
    const std::size_t writes = rig_.dio().log.size();
    rig_.run(5);
    EXPECT_EQ(rig_.dio().log.size(), writes) << "kept writing after the safe state took";
}

TEST_F(ServoSafetyTest, AmplifierOffFailureIsReportedAndRetried) {
    rig_.dio().fault = hal::Status::kBusError;
    rig_.controller().note_overload();
    rig_.tick();
    EXPECT_EQ(rig_.controller().status().amplifiers, AmplifierState::kUnknown);
    rig_.dio().fault = hal::Status::kOk;
    rig_.tick();
    EXPECT_EQ(rig_.first_amplifiers_off_tick(), rig_.controller().tick_count());
    EXPECT_EQ(rig_.controller().status().amplifiers, AmplifierState::kOff);
}

TEST_F(ServoSafetyTest, TripsLatchUntilAnExplicitReset) {
    rig_.controller().note_overload();
    const std::uint32_t trip = run_until_trip(10);
    const std::size_t dio_writes = rig_.dio().log.size();
    // The fault is gone and the learner is alive, but the servo stays off.
    rig_.run(200);
    EXPECT_EQ(rig_.controller().state(), ServoState::kTripped);
    EXPECT_EQ(rig_.controller().trip().cause, TripCause::kForceOverload);
    EXPECT_EQ(rig_.controller().trip().tick, trip);
    EXPECT_EQ(rig_.dio().log.size(), dio_writes);
    for (unsigned axis = 0; axis < kAxisCount; ++axis) {
        EXPECT_FALSE(rig_.dac_driven_since(axis, trip));
    }
    AxisPositions target{};
    EXPECT_EQ(rig_.controller().set_target(target, 9), hal::Status::kNotReady);
    EXPECT_EQ(rig_.enable(), hal::Status::kNotReady);
    EXPECT_FALSE(rig_.amplifier_on(kX));

    rig_.controller().reset_trip();
    EXPECT_EQ(rig_.controller().state(), ServoState::kDisabled);
    EXPECT_EQ(rig_.controller().trip().cause, TripCause::kNone);
    rig_.run(5);
    EXPECT_FALSE(rig_.amplifier_on(kX)) << "reset alone must not re-enable";
    ASSERT_EQ(rig_.enable(), hal::Status::kOk);
    EXPECT_TRUE(rig_.amplifier_on(kX));
    rig_.run(100);
    EXPECT_EQ(rig_.controller().state(), ServoState::kRunning);
}

}  // namespace
}  // namespace mitpar::firmware::servo::testing

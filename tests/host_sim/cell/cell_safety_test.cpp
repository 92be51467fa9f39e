// Safety through the whole stack, in simulated time: a stalled learner, a force overload
// and a frozen encoder each turn the amplifiers off (the DT1401 enable lines, read from
// the device model) within 2 servo ticks of the servo's trip, and the trip comes when
// the fault became detectable (heartbeat timeout; the saturated scan's arrival; the
// frozen-encoder count).
#include <gtest/gtest.h>

#include <functional>

#include "board/cage/cage_table.hpp"
#include "firmware/servo/servo_image.hpp"
#include "host_sim/cell/cell.hpp"
#include "host_sim/cell/native_engine.hpp"
#include "host_sim/plant/presets.hpp"

namespace mitpar::cell {
namespace {

namespace sv = firmware::servo;
using engine::kMillisecond;
using engine::kSecond;
using engine::SimTime;

std::uint16_t enable_mask() {
    return board::cage::all_amplifier_enables();
}

class SafetyRig : public ::testing::Test {
  protected:
    SafetyRig() : cell_(config()) {}

    static CellConfig config() {
        CellConfig c;
        c.plant = plant::preset("coke_can");
        c.seed = 3;
        c.engine = native_engine();
        return c;
    }

    sv::ServoImage& servo() {
        return dynamic_cast<engine::ImageAdapter<sv::ServoImage>&>(
                   *native().images().runner(hal::BoardId::kServo))
            .image();
    }
    NativeEngine& native() { return dynamic_cast<NativeEngine&>(cell_.engine()); }
    std::uint16_t enables() { return cell_.cage().dt1401().driven_lines() & enable_mask(); }
    std::uint32_t ticks() { return servo().controller().tick_count(); }
    SimTime tick_period() { return servo().tick_period() * engine::kMicrosecond; }

    // Runs instant by instant until `pred` holds (true) or `limit` passes (false).
    bool run_until(SimTime limit, std::function<bool()> pred) {
        if (pred()) {
            return true;
        }
        const engine::RunResult r = cell_.engine().run_until(
            limit, [](void* p) { return (*static_cast<std::function<bool()>*>(p))(); }, &pred);
        return r.reason == engine::StopReason::kCondition;
    }

    // Amplifiers on (the learner's heartbeat came) and a series running.
    void power_up() {
        cell_.command(hal::BoardId::kLearner, "start 1");
        ASSERT_TRUE(run_until(cell_.now() + kSecond, [&] { return enables() == enable_mask(); }))
            << "amplifiers never came on";
    }

    // The servo tick count at which all amplifiers were seen off.
    std::uint32_t off_tick(SimTime limit) {
        EXPECT_TRUE(run_until(limit, [&] { return enables() == 0; })) << "amplifiers stayed on";
        return ticks();
    }

    Cell cell_;
};

TEST_F(SafetyRig, StalledLearnerTurnsTheAmplifiersOff) {
    power_up();
    const SimTime stall_at = cell_.now() + 10 * kMillisecond;
    cell_.engine().faults().stall_image(stall_at, hal::BoardId::kLearner);
    ASSERT_TRUE(run_until(stall_at, [] { return false; }) ||
                cell_.now() >= stall_at - kMillisecond);
    const std::uint32_t heard = servo().counters().heartbeats_heard;
    // The servo hears no new heartbeat from here; it may not trip before its timeout.
    const SimTime timeout = sv::default_servo_config().heartbeat_timeout_us * engine::kMicrosecond;
    EXPECT_FALSE(run_until(stall_at + timeout / 2, [&] { return enables() == 0; }));
    const std::uint32_t at = off_tick(stall_at + 2 * timeout + kSecond);
    EXPECT_EQ(servo().counters().heartbeats_heard, heard);
    const sv::Trip& trip = servo().controller().trip();
    EXPECT_EQ(trip.cause, sv::TripCause::kHeartbeatLost);
    EXPECT_LE(at - trip.tick, 2u);
    // Detectable once the last heartbeat is a timeout old: at most a heartbeat period
    // before the stall, plus the timeout, plus two ticks.
    EXPECT_LE(cell_.now(), stall_at + timeout + 100 * kMillisecond + 2 * tick_period());
}

TEST_F(SafetyRig, SaturatedJr3TurnsTheAmplifiersOff) {
    power_up();
    const SimTime fault_at = cell_.now() + 20 * kMillisecond;
    cell_.engine().faults().saturate_jr3(fault_at, 2);  // Fz
    ASSERT_FALSE(run_until(fault_at - 1, [&] { return enables() == 0; }));
    const std::uint32_t at = off_tick(fault_at + 100 * kMillisecond);
    const sv::Trip& trip = servo().controller().trip();
    EXPECT_EQ(trip.cause, sv::TripCause::kForceOverload);
    EXPECT_LE(at - trip.tick, 2u);
    // The saturated scan leaves the plant at the next step and takes one more step to
    // reach the port word by word; force_io's abort then reaches the servo's next tick.
    EXPECT_LE(cell_.now(), fault_at + 2 * kMillisecond + 2 * tick_period());
}

TEST_F(SafetyRig, FrozenEncoderDuringAMoveTurnsTheAmplifiersOff) {
    power_up();
    // The first set point of the assembly moves Z; freeze its encoder once it is moving.
    ASSERT_TRUE(
        run_until(cell_.now() + 5 * kSecond, [&] { return servo().counters().set_points > 0; }));
    ASSERT_TRUE(run_until(cell_.now() + kSecond, [&] {
        return std::abs(cell_.cage().plant().axis(hal::Axis::kZ).velocity()) > 0.05;
    }));
    const SimTime freeze_at = cell_.now() + kMillisecond;
    cell_.engine().faults().freeze_encoder(freeze_at, 2);  // Z
    const std::uint16_t frozen_ticks = sv::default_servo_config().axes[2].frozen.ticks;
    const std::uint32_t at = off_tick(freeze_at + kSecond);
    const sv::Trip& trip = servo().controller().trip();
    EXPECT_TRUE(trip.cause == sv::TripCause::kFrozenEncoder ||
                trip.cause == sv::TripCause::kFollowingError)
        << sv::to_string(trip.cause);
    EXPECT_LE(at - trip.tick, 2u);
    // Detectable after `frozen_ticks` ticks of large drive; the drive first has to build
    // up against the frozen reading (the set point slews on), a few tens of ms at most.
    EXPECT_GE(cell_.now(), freeze_at + frozen_ticks * tick_period());
    EXPECT_LE(cell_.now(), freeze_at + 100 * kMillisecond);
}

}  // namespace
}  // namespace mitpar::cell

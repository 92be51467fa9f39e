// Safety through the whole stack, in simulated time, on either engine: a stalled learner,
// a force overload and a frozen encoder each turn the amplifiers off (the DT1401 enable
// lines, read from the device model) within 2 servo ticks of the servo's trip, and the
// trip comes when the fault became detectable (heartbeat timeout; the saturated scan's
// arrival; the frozen-encoder count). The native engine lets the rig read the servo
// image's state; on the emulated one the rig counts the tick handler's runs on the servo
// CPU and reads the trip off the servo's `status`, as an engineer at the cage would.
// Each engine's test file instantiates the suite.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <ostream>
#include <regex>
#include <string>

#include "board/cage/cage_table.hpp"
#include "firmware/servo/servo_image.hpp"
#include "host_sim/cell/cell.hpp"
#include "host_sim/cell/emulated_engine.hpp"
#include "host_sim/cell/native_engine.hpp"
#include "host_sim/plant/presets.hpp"

namespace mitpar::cell::safety {

namespace sv = firmware::servo;
using engine::kMillisecond;
using engine::kSecond;
using engine::SimTime;

// What the rig asks of the servo.
class ServoView {
  public:
    virtual ~ServoView() = default;
    virtual std::uint32_t ticks() = 0;
    // The latched trip: its cause's name (sv::to_string) and the tick it came at.
    struct TripSeen {
        std::string cause;
        std::uint32_t tick = 0;
    };
    virtual TripSeen trip() = 0;
    virtual std::uint32_t set_points() = 0;
};

class NativeServo final : public ServoView {
  public:
    explicit NativeServo(Cell& cell)
        : servo_(
              dynamic_cast<engine::ImageAdapter<sv::ServoImage>&>(
                  *dynamic_cast<NativeEngine&>(cell.engine()).images().runner(hal::BoardId::kServo))
                  .image()) {}
    std::uint32_t ticks() override { return servo_.controller().tick_count(); }
    TripSeen trip() override {
        const sv::Trip& t = servo_.controller().trip();
        return {sv::to_string(t.cause), t.tick};
    }
    std::uint32_t set_points() override { return servo_.counters().set_points; }

  private:
    sv::ServoImage& servo_;
};

class EmulatedServo final : public ServoView {
  public:
    explicit EmulatedServo(Cell& cell)
        : cell_(cell),
          cpu_(dynamic_cast<EmulatedEngine&>(cell.engine()).emulated().cpu(hal::BoardId::kServo)) {}
    // The image counts a tick as its handler starts: count entries, not returns.
    std::uint32_t ticks() override {
        return static_cast<std::uint32_t>(
            cpu_.interrupt_timing().entries(board::cage::kServoTickConfig.vector));
    }
    TripSeen trip() override {
        const std::string status = cell_.command(hal::BoardId::kServo, "status");
        std::smatch m;
        if (!std::regex_search(
                status, m,
                std::regex("trip: ([a-z ]+?)( axis \\S+)?( \\(.*\\))? at tick ([0-9]+)"))) {
            ADD_FAILURE() << "no trip in the servo's status:\n" << status;
            return {};
        }
        return {m[1].str(), static_cast<std::uint32_t>(std::stoul(m[4].str()))};
    }
    std::uint32_t set_points() override {
        const std::string status = cell_.command(hal::BoardId::kServo, "status");
        std::smatch m;
        return std::regex_search(status, m, std::regex("set points ([0-9]+) accepted"))
                   ? static_cast<std::uint32_t>(std::stoul(m[1].str()))
                   : 0;
    }

  private:
    Cell& cell_;
    emulated::EmulatedCpu& cpu_;
};

enum class Engine { kNative, kEmulated };

inline void PrintTo(Engine engine, std::ostream* out) {
    *out << (engine == Engine::kNative ? "native" : "emulated");
}

inline std::string engine_name(const ::testing::TestParamInfo<Engine>& info) {
    return info.param == Engine::kNative ? "Native" : "Emulated";
}

class SafetyRig : public ::testing::TestWithParam<Engine> {
  protected:
    SafetyRig() : cell_(config()) {
        if (GetParam() == Engine::kNative) {
            servo_ = std::make_unique<NativeServo>(cell_);
        } else {
            servo_ = std::make_unique<EmulatedServo>(cell_);
        }
    }

    CellConfig config() {
        CellConfig c;
        c.plant = plant::preset("coke_can");
        c.seed = 3;
        c.engine = GetParam() == Engine::kNative
                       ? native_engine()
                       : emulated_engine(MITPAR_M68K_BUILD_DIR "/firmware");
        return c;
    }

    std::uint16_t enables() {
        return cell_.cage().dt1401().driven_lines() & board::cage::all_amplifier_enables();
    }
    SimTime tick_period() {
        return sv::default_servo_config().tick_period_us * engine::kMicrosecond;
    }

    // Runs step by step until `pred` holds (true) or `limit` passes (false).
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
        ASSERT_TRUE(run_until(cell_.now() + kSecond, [&] {
            return enables() == board::cage::all_amplifier_enables();
        })) << "amplifiers never came on";
    }

    // The servo tick count at which all amplifiers were seen off.
    std::uint32_t off_tick(SimTime limit) {
        EXPECT_TRUE(run_until(limit, [&] { return enables() == 0; })) << "amplifiers stayed on";
        return servo_->ticks();
    }

    Cell cell_;
    std::unique_ptr<ServoView> servo_;
};

TEST_P(SafetyRig, StalledLearnerTurnsTheAmplifiersOff) {
    power_up();
    const SimTime stall_at = cell_.now() + 10 * kMillisecond;
    cell_.engine().faults().stall_image(stall_at, hal::BoardId::kLearner);
    ASSERT_TRUE(run_until(stall_at, [] { return false; }) ||
                cell_.now() >= stall_at - kMillisecond);
    // The servo hears no new heartbeat from here; it may not trip before its timeout.
    const SimTime timeout = sv::default_servo_config().heartbeat_timeout_us * engine::kMicrosecond;
    EXPECT_FALSE(run_until(stall_at + timeout / 2, [&] { return enables() == 0; }));
    const std::uint32_t at = off_tick(stall_at + 2 * timeout + kSecond);
    const SimTime off_at = cell_.now();
    const ServoView::TripSeen trip = servo_->trip();
    EXPECT_EQ(trip.cause, sv::to_string(sv::TripCause::kHeartbeatLost));
    EXPECT_LE(at - trip.tick, 2u);
    // Detectable once the last heartbeat is a timeout old: at most a heartbeat period
    // before the stall, plus the timeout, plus two ticks.
    EXPECT_LE(off_at, stall_at + timeout + 100 * kMillisecond + 2 * tick_period());
}

TEST_P(SafetyRig, SaturatedJr3TurnsTheAmplifiersOff) {
    power_up();
    const SimTime fault_at = cell_.now() + 20 * kMillisecond;
    cell_.engine().faults().saturate_jr3(fault_at, 2);  // Fz
    ASSERT_FALSE(run_until(fault_at - 1, [&] { return enables() == 0; }));
    const std::uint32_t at = off_tick(fault_at + 100 * kMillisecond);
    const SimTime off_at = cell_.now();
    const ServoView::TripSeen trip = servo_->trip();
    EXPECT_EQ(trip.cause, sv::to_string(sv::TripCause::kForceOverload));
    EXPECT_LE(at - trip.tick, 2u);
    // The saturated scan leaves the plant at the next step and takes one more step to
    // reach the port word by word; force_io's abort then reaches the servo's next tick.
    // On the 68020 force_io finds it later: its background, where the capture and the
    // overload check run, is behind the port by tens of milliseconds (README, "The real
    // images together"); the bound there is what it was measured at, with room.
    const SimTime detection =
        GetParam() == Engine::kNative ? 2 * kMillisecond + 2 * tick_period() : 50 * kMillisecond;
    std::printf("saturated JR3 to amplifiers off: %.1f ms\n",
                static_cast<double>(off_at - fault_at) / kMillisecond);
    EXPECT_LE(off_at, fault_at + detection);
}

TEST_P(SafetyRig, FrozenEncoderDuringAMoveTurnsTheAmplifiersOff) {
    power_up();
    // The first set point of the assembly moves Z; freeze its encoder once it is moving.
    ASSERT_TRUE(run_until(cell_.now() + 5 * kSecond, [&] {
        return std::abs(cell_.cage().plant().axis(hal::Axis::kZ).velocity()) > 0.05;
    }));
    const SimTime freeze_at = cell_.now() + kMillisecond;
    cell_.engine().faults().freeze_encoder(freeze_at, 2);  // Z
    const std::uint16_t frozen_ticks = sv::default_servo_config().axes[2].frozen.ticks;
    const std::uint32_t at = off_tick(freeze_at + kSecond);
    const SimTime off_at = cell_.now();
    const ServoView::TripSeen trip = servo_->trip();
    EXPECT_TRUE(trip.cause == sv::to_string(sv::TripCause::kFrozenEncoder) ||
                trip.cause == sv::to_string(sv::TripCause::kFollowingError))
        << trip.cause;
    EXPECT_LE(at - trip.tick, 2u);
    EXPECT_GT(servo_->set_points(), 0u);
    // Detectable after `frozen_ticks` ticks of large drive; the drive first has to build
    // up against the frozen reading (the set point slews on), a few tens of ms at most.
    EXPECT_GE(off_at, freeze_at + frozen_ticks * tick_period());
    EXPECT_LE(off_at, freeze_at + 100 * kMillisecond);
}

}  // namespace mitpar::cell::safety

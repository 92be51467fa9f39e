// The servo tick on a simulated robot: PD convergence, set-point slewing, DAC wiring,
// target validation and the status text. Simulated time only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "firmware/servo/status_format.hpp"
#include "tests/firmware/servo/servo_rig.hpp"

namespace mitpar::firmware::servo::testing {
namespace {

constexpr unsigned kX = 0;
constexpr unsigned kTilt = 5;

class ServoControllerTest : public ::testing::Test {
  protected:
    void SetUp() override {
        ASSERT_EQ(rig_.controller().init(), hal::Status::kOk);
        rig_.run(10);
        ASSERT_EQ(rig_.enable(), hal::Status::kOk);
    }

    AxisPositions hold() const {
        AxisPositions p{};
        for (unsigned i = 0; i < kAxisCount; ++i) {
            p[i] = static_cast<float>(rig_.plant(i).position());
        }
        return p;
    }

    ServoRig rig_;
};

TEST_F(ServoControllerTest, InitWritesTheSafeStateAndEnableTurnsTheAmplifiersOn) {
    const auto& log = rig_.dio().log;
    ASSERT_EQ(log.size(), 2u);
    EXPECT_EQ(log[0].mask, rig_.enable_mask());
    EXPECT_EQ(log[0].value, 0);
    EXPECT_EQ(log[1].value, rig_.enable_mask());
    for (unsigned axis = 0; axis < kAxisCount; ++axis) {
        EXPECT_TRUE(rig_.amplifier_on(axis));
    }
    EXPECT_EQ(rig_.controller().state(), ServoState::kRunning);
}

TEST_F(ServoControllerTest, PdConvergesToASetPointWithoutLargeOvershoot) {
    AxisPositions target = hold();
    target[kX] = 0.5f;     // in
    target[kTilt] = 0.2f;  // rad
    ASSERT_EQ(rig_.controller().set_target(target, 7), hal::Status::kOk);
    double peak_x = 0.0;
    double peak_tilt = 0.0;
    for (int i = 0; i < 1500; ++i) {
        rig_.tick();
        peak_x = std::max(peak_x, rig_.plant(kX).position());
        peak_tilt = std::max(peak_tilt, rig_.plant(kTilt).position());
    }
    const AxisLimits& x = rig_.config().axes[kX].limits;
    const AxisLimits& tilt = rig_.config().axes[kTilt].limits;
    EXPECT_NEAR(rig_.plant(kX).position(), 0.5, x.in_position);
    EXPECT_NEAR(rig_.plant(kTilt).position(), 0.2, tilt.in_position);
    // "Large" overshoot: more than 2 % of the step.
    EXPECT_LT(peak_x - 0.5, 0.5 * 0.02);
    EXPECT_LT(peak_tilt - 0.2, 0.2 * 0.02);
    const ServoStatus status = rig_.controller().status();
    EXPECT_TRUE(status.move_done);
    EXPECT_EQ(status.move_id, 7u);
    EXPECT_EQ(status.state, ServoState::kRunning);
    EXPECT_NEAR(status.axes[kX].position, 0.5f, x.in_position);
    EXPECT_NEAR(status.axes[kX].velocity, 0.0f, 0.01f);
}

TEST_F(ServoControllerTest, ACorrectiveMoveOvershootsLessThanTheServoErrorSpec) {
    // The thesis's corrective move (0.010 in) against its 0.0005 in servo error spec.
    AxisPositions target = hold();
    target[kX] = 0.010f;
    ASSERT_EQ(rig_.controller().set_target(target, 4), hal::Status::kOk);
    double peak = 0.0;
    for (int i = 0; i < 300; ++i) {
        rig_.tick();
        peak = std::max(peak, rig_.plant(kX).position());
    }
    EXPECT_LT(peak - 0.010, 0.0005);
    EXPECT_NEAR(rig_.plant(kX).position(), 0.010, 0.0005);
    EXPECT_TRUE(rig_.controller().status().move_done);
}

TEST_F(ServoControllerTest, RateLimiterSlewsAStepInTheTarget) {
    AxisPositions target = hold();
    const float start = rig_.controller().status().axes[kX].set_point;
    target[kX] = start + 0.5f;
    ASSERT_EQ(rig_.controller().set_target(target, 1), hal::Status::kOk);
    const AxisConfig& x = rig_.config().axes[kX];
    const float step = x.limits.max_rate * static_cast<float>(rig_.config().tick_period_us) * 1e-6f;
    float previous = start;
    unsigned ticks_to_target = 0;
    for (unsigned i = 1; i <= 400; ++i) {
        rig_.tick();
        const float sp = rig_.controller().status().axes[kX].set_point;
        ASSERT_LE(sp - previous, step * 1.001f) << "set point jumped at tick " << i;
        ASSERT_GE(sp, previous) << "set point went back at tick " << i;
        if (i == 1) {
            EXPECT_NEAR(sp - previous, step, step * 1e-3f);
        }
        if (ticks_to_target == 0 && std::abs(sp - target[kX]) < step * 1e-3f) {
            ticks_to_target = i;
        }
        previous = sp;
    }
    EXPECT_EQ(ticks_to_target, static_cast<unsigned>(std::ceil(0.5f / step - 1e-3f)));
    // The drive follows the ramp: it never saturates on a 2 in/s slew (the stiff X loop's
    // kick at the start of the ramp is its largest drive, about 5 V).
    for (const DacWrite& w : rig_.dt1401().log) {
        EXPECT_LT(std::abs(FakeDac::volts(w.counts)), x.limits.dac_volts * 0.75f);
    }
}

TEST_F(ServoControllerTest, PublishedUnitsAreTheStatusAndFollowEveryChange) {
    AxisPositions target = hold();
    target[kX] = 0.05f;
    ASSERT_EQ(rig_.controller().set_target(target, 3), hal::Status::kOk);
    float position[kAxisCount];
    float error[kAxisCount];
    for (int i = 0; i < 40; ++i) {
        rig_.tick();
        // Reused where nothing changed, converted where it did: always the status's values.
        rig_.controller().positions_and_errors(position, error);
        const ServoStatus status = rig_.controller().status();
        for (unsigned axis = 0; axis < kAxisCount; ++axis) {
            ASSERT_EQ(position[axis], status.axes[axis].position) << axis << " tick " << i;
            ASSERT_EQ(error[axis], status.axes[axis].following_error) << axis << " tick " << i;
        }
    }
    EXPECT_GT(position[kX], 0.0f);
    EXPECT_NE(error[kX], 0.0f) << "X is slewing: its set point leads it";
}

TEST_F(ServoControllerTest, DrivesGoToTheConfiguredDacBoardsAndChannels) {
    rig_.run(3);
    for (unsigned axis = 0; axis < kAxisCount; ++axis) {
        const FakeDac& dac = rig_.dac_of(axis);
        const bool written = std::any_of(dac.log.begin(), dac.log.end(), [&](const DacWrite& w) {
            return w.tick == rig_.controller().tick_count() && w.channel == rig_.dac_channel(axis);
        });
        EXPECT_TRUE(written) << hal::name_of(hal::axis_at(axis));
    }
    EXPECT_FALSE(rig_.on_eight_channel_dac(kX));
    EXPECT_TRUE(rig_.on_eight_channel_dac(kTilt));
}

TEST_F(ServoControllerTest, TargetsOutsideTravelOrNotANumberAreRefusedWhole) {
    AxisPositions target = hold();
    target[kX] = 0.25f;
    target[kTilt] = rig_.config().axes[kTilt].limits.travel_max + 0.01f;
    EXPECT_EQ(rig_.controller().set_target(target, 2), hal::Status::kInvalidArgument);
    target[kTilt] = std::nanf("");
    EXPECT_EQ(rig_.controller().set_target(target, 3), hal::Status::kInvalidArgument);
    rig_.run(200);
    EXPECT_NEAR(rig_.plant(kX).position(), hold()[kX], 1e-3);
    EXPECT_EQ(rig_.controller().status().move_id, 0u);
    EXPECT_NEAR(rig_.controller().status().axes[kX].target, 0.0f, 1e-3f);
}

TEST_F(ServoControllerTest, StatusTextNamesAxesErrorsAndAmplifierState) {
    char text[2048];
    rig_.run(5);
    FormatResult r = format_status(rig_.controller().status(), text, sizeof text);
    EXPECT_FALSE(r.truncated);
    EXPECT_EQ(r.length, std::strlen(text));
    std::string s(text);
    EXPECT_NE(s.find("servo running, amplifiers on"), std::string::npos) << s;
    EXPECT_NE(s.find("trip: none"), std::string::npos) << s;
    EXPECT_NE(s.find("following error"), std::string::npos) << s;
    for (const char* name : hal::kAxisNames) {
        EXPECT_NE(s.find(std::string("\n") + name + " "), std::string::npos) << name;
    }

    rig_.controller().note_overload();
    rig_.tick();
    r = format_status(rig_.controller().status(), text, sizeof text);
    s = text;
    EXPECT_NE(s.find("servo tripped, amplifiers off"), std::string::npos) << s;
    EXPECT_EQ(s.find("in position"), std::string::npos) << "a tripped axis is not in position";
    EXPECT_NE(
        s.find("trip: force overload at tick " + std::to_string(rig_.controller().tick_count())),
        std::string::npos)
        << s;
}

TEST_F(ServoControllerTest, StatusTextReportsTruncationInABoundedBuffer) {
    char text[64];
    std::memset(text, 'x', sizeof text);
    const FormatResult r = format_status(rig_.controller().status(), text, sizeof text);
    EXPECT_TRUE(r.truncated);
    EXPECT_EQ(r.length, sizeof text - 1);
    EXPECT_EQ(text[sizeof text - 1], '\0');
    EXPECT_EQ(std::string(text).substr(r.length - 4), kTruncationMark);

    char tiny[2] = {'x', 'x'};
    EXPECT_TRUE(format_status(rig_.controller().status(), tiny, sizeof tiny).truncated);
    EXPECT_STREQ(tiny, ".");
}

// The wiring comes from the composition; the controller still refuses one that would
// drive two axes from one output or read two from one encoder, and writes nothing then.
TEST(ServoWiring, InitRefusesAnEncoderDacOrEnableLineSharedByTwoAxes) {
    std::uint32_t stamp = 0;
    FakeDac two_channel{2, stamp};
    FakeDac eight_channel{8, stamp};
    FakeDigitalIo dio{stamp};
    FakeEncoderBank encoders{10};
    const auto init_with = [&](auto rewire) {
        HalAxisDrives axes =
            rig_wiring<hal::EncoderBank, hal::AnalogOutput>(encoders, two_channel, eight_channel);
        rewire(axes);
        ServoController controller(default_servo_config(), HalServoDevices{dio, axes});
        return controller.init();
    };
    using Axes = HalAxisDrives;
    EXPECT_EQ(init_with([](Axes& a) { a[3].encoder_channel = a[0].encoder_channel; }),
              hal::Status::kInvalidArgument);
    EXPECT_EQ(init_with([](Axes& a) { a[3].amplifier_enable = a[1].amplifier_enable; }),
              hal::Status::kInvalidArgument);
    EXPECT_EQ(init_with([](Axes& a) { a[3].amplifier_enable = 0; }), hal::Status::kInvalidArgument);
    EXPECT_EQ(init_with([](Axes& a) {
                  a[3] = {a[3].encoder, 3, a[2].dac, a[2].dac_channel, 1u << 3};
              }),
              hal::Status::kInvalidArgument);
    EXPECT_EQ(init_with([&](Axes& a) { a[1].encoder = nullptr; }), hal::Status::kInvalidArgument);
    EXPECT_EQ(init_with([&](Axes& a) { a[2].encoder_channel = 10; }),
              hal::Status::kInvalidArgument);
    EXPECT_EQ(init_with([](Axes& a) { a[4].dac_channel = 8; }), hal::Status::kInvalidArgument);
    EXPECT_EQ(init_with([](Axes& a) { a[5].dac = nullptr; }), hal::Status::kInvalidArgument);
    EXPECT_TRUE(dio.log.empty());
    EXPECT_TRUE(two_channel.log.empty() && eight_channel.log.empty());
    EXPECT_EQ(init_with([](Axes&) {}), hal::Status::kOk);
    EXPECT_FALSE(dio.log.empty());
}

}  // namespace
}  // namespace mitpar::firmware::servo::testing

#include "firmware/force_io/force_io_service.hpp"

#include <gtest/gtest.h>

#include <array>

#include "tests/firmware/force_io/simulated_jr3.hpp"

namespace mitpar::firmware::force_io {
namespace {

using testing::kQuantum;
using testing::SimulatedJr3;

constexpr std::uint32_t kOffsetSamples = 16;
constexpr std::uint32_t kRun = 84;
constexpr std::uint32_t kTimeout = 400;

ForceIoConfig test_config() {
    ForceIoConfig config{};
    config.lowpass_alpha = 1.0F;  // sample counts below are exact without filter lag
    config.offset_reset.samples = kOffsetSamples;
    config.settle.run_samples = kRun;
    config.settle.timeout_samples = kTimeout;
    return config;
}

const Wrench kBias{0.8F, -0.3F, 1.3F, 0.2F, 0.4F, -0.1F};  // no contact: offsets

Wrench plus(const Wrench& a, const Wrench& b) {
    Wrench out{};
    for (std::size_t i = 0; i < kWrenchComponents; ++i) {
        out[i] = a[i] + b[i];
    }
    return out;
}

class ForceIoServiceTest : public ::testing::Test {
  protected:
    void SetUp() override {
        ASSERT_EQ(service_.configure(test_config()), hal::Status::kOk);
        service_.start(0);
    }

    void reset_offsets() {
        service_.begin_offset_reset();
        for (std::uint32_t n = 1; n < kOffsetSamples; ++n) {
            ASSERT_EQ(sensor_.scan(kBias).event, ForceEvent::kNone);
        }
        ASSERT_EQ(sensor_.scan(kBias).event, ForceEvent::kOffsetsReset);
    }

    // Scans a constant contact wrench (plus the bias) until an event.
    StepResult settle_on(const Wrench& contact, float dz_in) {
        service_.begin_settle(dz_in);
        for (std::uint32_t n = 0; n < kTimeout; ++n) {
            const StepResult step = sensor_.scan(plus(kBias, contact));
            if (step.event != ForceEvent::kNone || step.abort) {
                return step;
            }
        }
        return StepResult{};
    }

    ForceIoService service_{};
    SimulatedJr3 sensor_{service_};
};

TEST_F(ForceIoServiceTest, OffsetResetRemovesTheNoContactReading) {
    sensor_.scan(kBias);
    EXPECT_NEAR(service_.forces()[index(WrenchComponent::kFz)], 1.3F, kQuantum);
    reset_offsets();
    for (std::size_t i = 0; i < kWrenchComponents; ++i) {
        EXPECT_NEAR(service_.offsets()[i], kBias[i], kQuantum) << i;
    }
    sensor_.scan(plus(kBias, Wrench{0, 0, 2.0F, 0, -0.5F, 0}));
    EXPECT_NEAR(service_.forces()[index(WrenchComponent::kFx)], 0.0F, kQuantum);
    EXPECT_NEAR(service_.forces()[index(WrenchComponent::kFz)], 2.0F, kQuantum);
    EXPECT_NEAR(service_.forces()[index(WrenchComponent::kMy)], -0.5F, kQuantum);
}

TEST_F(ForceIoServiceTest, SettlesAfterTheRingingPlusOneRunOfSamples) {
    reset_offsets();
    service_.begin_settle(0.025F);
    constexpr std::uint32_t kRinging = 25;
    for (std::uint32_t n = 0; n < kRinging; ++n) {
        const float ring = (n % 2 == 0) ? 0.4F : -0.4F;
        ASSERT_EQ(sensor_.scan(plus(kBias, Wrench{ring, 0, 1.0F, 0, 0, 0})).event,
                  ForceEvent::kNone);
    }
    for (std::uint32_t n = 1; n < kRun; ++n) {
        ASSERT_EQ(sensor_.scan(plus(kBias, Wrench{0.5F, 0, 1.0F, 0, 0, 0})).event,
                  ForceEvent::kNone)
            << n;
    }
    const StepResult step = sensor_.scan(plus(kBias, Wrench{0.5F, 0, 1.0F, 0, 0, 0}));
    ASSERT_EQ(step.event, ForceEvent::kSettled);
    EXPECT_EQ(step.settled.samples, kRinging + kRun);
    EXPECT_NEAR(step.settled.task.fx, 0.5F, kQuantum);
    EXPECT_NEAR(step.settled.task.fz, 1.0F, kQuantum);
    EXPECT_FALSE(step.settled.derivatives.valid);  // first move after the offset reset
    EXPECT_EQ(service_.status().settle, SettleState::kSettled);
}

TEST_F(ForceIoServiceTest, DerivativesComeFromConsecutiveSettledMoves) {
    reset_offsets();
    const StepResult first = settle_on(Wrench{-0.45F, 0, -0.002F, 0, 1.55F, 0}, 0.025F);
    ASSERT_EQ(first.event, ForceEvent::kSettled);
    const StepResult second = settle_on(Wrench{-0.64F, 0, -0.005F, 0, 2.18F, 0}, 0.025F);
    ASSERT_EQ(second.event, ForceEvent::kSettled);
    const ForceDerivatives& d = second.settled.derivatives;
    ASSERT_TRUE(d.valid);
    EXPECT_FLOAT_EQ(second.settled.dz_in, 0.025F);
    const float tolerance = 2.0F * kQuantum / 0.025F;
    EXPECT_NEAR(d.dfx_dz, -0.19F / 0.025F, tolerance);
    EXPECT_NEAR(d.dfz_dz, -0.003F / 0.025F, tolerance);
    EXPECT_NEAR(d.dftheta_dz, 0.63F / 0.025F, tolerance);
    EXPECT_FLOAT_EQ(d.dfx_dz, (second.settled.task.fx - first.settled.task.fx) / 0.025F);
}

TEST_F(ForceIoServiceTest, NoiseAboveTheBandTimesOutWithTheBestAverage) {
    reset_offsets();
    service_.begin_settle(0.01F);
    StepResult step{};
    std::uint32_t n = 0;
    while (step.event == ForceEvent::kNone && n < 2 * kTimeout) {
        const float noise = (n % 2 == 0) ? 0.04F : -0.04F;  // ±0.04 lb: 0.08 p-p
        step = sensor_.scan(plus(kBias, Wrench{0, 0, 3.0F + noise, 0, 0, 0}));
        ++n;
    }
    EXPECT_EQ(step.event, ForceEvent::kSettleTimeout);
    EXPECT_EQ(n, kTimeout);
    EXPECT_EQ(step.settled.samples, kTimeout);
    EXPECT_NEAR(step.settled.task.fz, 3.0F, 0.05F);
}

TEST_F(ForceIoServiceTest, OverloadAbortsOnceStopsTheSettleAndStaysLatched) {
    reset_offsets();
    service_.begin_settle(0.05F);
    sensor_.scan(plus(kBias, Wrench{0, 0, 10.0F, 0, 0, 0}));
    const StepResult step = sensor_.scan(plus(kBias, Wrench{0, 0, 46.0F, 0, 0, 0}));
    EXPECT_EQ(step.abort.reason, AbortReason::kOverload);
    EXPECT_EQ(step.abort.component, WrenchComponent::kFz);
    EXPECT_NEAR(step.abort.value, 46.0F, kQuantum);
    EXPECT_EQ(service_.status().settle, SettleState::kIdle);
    // Reported once; still latched.
    EXPECT_FALSE(sensor_.scan(plus(kBias, Wrench{0, 0, 46.0F, 0, 0, 0})).abort);
    EXPECT_EQ(service_.latched_abort().reason, AbortReason::kOverload);
    // Acknowledged while still overloaded: raised again.
    service_.acknowledge_abort();
    EXPECT_TRUE(sensor_.scan(plus(kBias, Wrench{0, 0, 46.0F, 0, 0, 0})).abort);
    service_.acknowledge_abort();
    EXPECT_FALSE(sensor_.scan(kBias).abort);
}

TEST_F(ForceIoServiceTest, SaturatedChannelAborts) {
    RawCounts raw = testing::counts_for(kBias);
    raw[1] = 16384;
    const StepResult step = sensor_.scan(raw);
    EXPECT_EQ(step.abort.reason, AbortReason::kSaturation);
    EXPECT_EQ(step.abort.component, WrenchComponent::kFy);
}

TEST_F(ForceIoServiceTest, SilentSensorAbortsAsDisconnected) {
    sensor_.scan(kBias);
    const hal::Microseconds last = sensor_.now();
    const hal::Microseconds allowed = 143 * 70;
    EXPECT_FALSE(service_.poll(last + allowed).abort);
    const StepResult step = service_.poll(last + allowed + 1);
    EXPECT_EQ(step.abort.reason, AbortReason::kDisconnected);
    EXPECT_FALSE(service_.status().connected);
    sensor_.advance(allowed + 1);
    sensor_.scan(kBias);
    EXPECT_TRUE(service_.status().connected);
    EXPECT_EQ(service_.latched_abort().reason, AbortReason::kDisconnected);
}

TEST_F(ForceIoServiceTest, GarbageWithoutFramesCountsAsSilence) {
    sensor_.scan(kBias);
    const hal::Microseconds last = sensor_.now();
    StepResult step{};
    for (hal::Microseconds t = last; t <= last + 143 * 71; t += 100) {
        service_.push_word(0x1234, t);  // data-looking words, never a frame
        step = service_.poll(t);
        if (step.abort) {
            break;
        }
    }
    EXPECT_EQ(step.abort.reason, AbortReason::kDisconnected);
}

TEST_F(ForceIoServiceTest, ContactDuringOffsetResetFailsIt) {
    service_.begin_offset_reset();
    StepResult step{};
    for (std::uint32_t n = 0; n < kOffsetSamples; ++n) {
        step = sensor_.scan(plus(kBias, Wrench{0, 0, n == 5 ? 1.0F : 0.0F, 0, 0, 0}));
    }
    EXPECT_EQ(step.event, ForceEvent::kOffsetResetFailed);
    EXPECT_FLOAT_EQ(service_.offsets()[index(WrenchComponent::kFz)], 0.0F);
}

TEST(ForceIoServiceBatch, WordsMergedIntoABatchGiveTheMergeOfTheirOwnSteps) {
    ForceIoService single;
    ForceIoService batched;
    for (ForceIoService* service : {&single, &batched}) {
        ASSERT_EQ(service->configure(test_config()), hal::Status::kOk);
        service->start(0);
        service->begin_offset_reset();
    }
    Jr3Encoder encoder;
    std::array<std::uint16_t, kWordsPerScan> words{};
    bool reset_seen = false;
    for (std::uint32_t n = 0; n < kOffsetSamples; ++n) {
        const auto value = static_cast<std::int16_t>(100 + 2 * n);
        encoder.scan(RawCounts{value, value, value, value, value, value}, kChannelExcitation, 0,
                     words);
        StepResult expected{};
        StepResult got{};
        for (const std::uint16_t word : words) {
            merge(expected, single.push_word(word, n));
            batched.push_word(word, n, got);
        }
        EXPECT_EQ(got.sample, expected.sample) << n;
        EXPECT_EQ(got.event, expected.event) << n;
        EXPECT_EQ(static_cast<bool>(got.abort), static_cast<bool>(expected.abort)) << n;
        reset_seen = reset_seen || got.event == ForceEvent::kOffsetsReset;
    }
    EXPECT_TRUE(reset_seen);
    for (std::size_t i = 0; i < kWrenchComponents; ++i) {
        EXPECT_EQ(batched.status().offsets[i], single.status().offsets[i]) << i;
    }
}

TEST(ForceIoConfigTest, InvalidConfigurationIsRefusedAndTheOldOneKept) {
    ForceIoService service;
    ForceIoConfig bad = test_config();
    bad.settle.timeout_samples = bad.settle.run_samples;
    EXPECT_EQ(service.configure(bad), hal::Status::kInvalidArgument);
    bad = test_config();
    bad.lowpass_alpha = 0.0F;
    EXPECT_EQ(service.configure(bad), hal::Status::kInvalidArgument);
    EXPECT_EQ(service.config().settle.run_samples, ForceIoConfig{}.settle.run_samples);
    EXPECT_EQ(validate(ForceIoConfig{}), hal::Status::kOk);
}

}  // namespace
}  // namespace mitpar::firmware::force_io

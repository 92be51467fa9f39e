#include "firmware/force_io/settle_detector.hpp"

#include <gtest/gtest.h>

namespace mitpar::firmware::force_io {
namespace {

constexpr std::uint32_t kRun = 84;
constexpr std::uint32_t kTimeout = 500;

SettleConfig config() {
    SettleConfig c{};
    c.run_samples = kRun;
    c.timeout_samples = kTimeout;
    return c;
}

// Fz ringing at ±amplitude around 2 lb, alternating sign each sample.
Wrench sample(std::uint32_t n, float amplitude) {
    const float sign = (n % 2 == 0) ? 1.0F : -1.0F;
    return Wrench{0.3F, 0.0F, 2.0F + sign * amplitude, 0.0F, -1.0F, 0.0F};
}

TEST(SettleRunSamples, CoversMoreThanOnePeriodOfTheLowestMode) {
    const std::uint32_t n = settle_run_samples(12.0F, 1000.0F);
    EXPECT_GT(n / 1000.0, 1.0 / 12.0);
    EXPECT_LE((n - 1) / 1000.0, 1.0 / 12.0);
    EXPECT_EQ(settle_run_samples(0.0F, 1000.0F), 0U);
}

TEST(SettleDetector, SettlesOnTheRunSamplethInBandSampleAfterTheRinging) {
    SettleDetector detector;
    detector.begin(config());
    constexpr std::uint32_t kRinging = 37;
    std::uint32_t n = 0;
    for (; n < kRinging; ++n) {
        ASSERT_EQ(detector.add(sample(n, 0.5F)), SettleState::kSettling) << n;
    }
    // In band (peak to peak 0.04 lb < 0.05 lb): the first of these starts the run.
    for (std::uint32_t k = 1; k < kRun; ++k, ++n) {
        ASSERT_EQ(detector.add(sample(n, 0.02F)), SettleState::kSettling) << k;
    }
    EXPECT_EQ(detector.add(sample(n, 0.02F)), SettleState::kSettled);
    EXPECT_EQ(detector.samples_seen(), kRinging + kRun);
    EXPECT_NEAR(detector.mean()[index(WrenchComponent::kFz)], 2.0F, 0.02F);
    EXPECT_FLOAT_EQ(detector.mean()[index(WrenchComponent::kMy)], -1.0F);
    // Stays settled until the next move.
    EXPECT_EQ(detector.add(sample(n, 5.0F)), SettleState::kSettled);
}

TEST(SettleDetector, OneSampleOutOfTheBandRestartsTheRun) {
    SettleDetector detector;
    detector.begin(config());
    for (std::uint32_t n = 0; n < kRun - 1; ++n) {
        ASSERT_EQ(detector.add(sample(n, 0.01F)), SettleState::kSettling);
    }
    Wrench bump = sample(0, 0.0F);
    bump[index(WrenchComponent::kMy)] += 0.06F;
    EXPECT_EQ(detector.add(bump), SettleState::kSettling);
    EXPECT_EQ(detector.run_length(), 1U);
}

TEST(SettleDetector, UnmonitoredAxesDoNotHoldItBack) {
    SettleConfig c = config();
    c.monitored[index(WrenchComponent::kFz)] = false;
    SettleDetector detector;
    detector.begin(c);
    for (std::uint32_t n = 0; n < kRun - 1; ++n) {
        ASSERT_EQ(detector.add(sample(n, 1.0F)), SettleState::kSettling);
    }
    EXPECT_EQ(detector.add(sample(kRun - 1, 1.0F)), SettleState::kSettled);
}

TEST(SettleDetector, NoiseAboveTheBandNeverSettlesAndTimesOut) {
    SettleDetector detector;
    detector.begin(config());
    std::uint32_t n = 0;
    for (; n < kTimeout - 1; ++n) {
        ASSERT_EQ(detector.add(sample(n, 0.03F)), SettleState::kSettling) << n;  // 0.06 p-p
    }
    EXPECT_EQ(detector.add(sample(n, 0.03F)), SettleState::kTimedOut);
}

TEST(SettleDetector, IdleUntilBegun) {
    SettleDetector detector;
    EXPECT_EQ(detector.add(sample(0, 0.0F)), SettleState::kIdle);
}

}  // namespace
}  // namespace mitpar::firmware::force_io

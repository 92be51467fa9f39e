#include "learner/random.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mitpar::learner {
namespace {

TEST(Random, SameSeedSameStream) {
    Random a(42), b(42), c(43);
    bool differs = false;
    for (int i = 0; i < 100; ++i) {
        const std::uint32_t va = a.next_u32();
        EXPECT_EQ(va, b.next_u32());
        differs |= va != c.next_u32();
    }
    EXPECT_TRUE(differs);
}

TEST(Random, UniformIsInUnitInterval) {
    Random r(7);
    double sum = 0.0;
    constexpr int kN = 20000;
    for (int i = 0; i < kN; ++i) {
        const double u = r.uniform();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        sum += u;
    }
    EXPECT_NEAR(sum / kN, 0.5, 0.01);
}

TEST(Random, PlusOrMinusOneIsBalanced) {
    Random r(3);
    int sum = 0;
    for (int i = 0; i < 10000; ++i) {
        const int v = r.plus_or_minus_one();
        ASSERT_TRUE(v == 1 || v == -1);
        sum += v;
    }
    EXPECT_LT(std::abs(sum), 400);
}

TEST(Random, ClippedGaussianClampsAtTwoSigma) {
    // ±5° tilt as 2σ (host_sim/plant/initial_errors.hpp): σ = 2.5.
    Random r(11);
    constexpr int kN = 50000;
    int at_clip = 0, within_one_sigma = 0;
    double sum = 0.0;
    for (int i = 0; i < kN; ++i) {
        const double v = r.clipped_gaussian(2.5);
        ASSERT_LE(std::fabs(v), 5.0);
        at_clip += std::fabs(v) == 5.0 ? 1 : 0;
        within_one_sigma += std::fabs(v) <= 2.5 ? 1 : 0;
        sum += v;
    }
    // Gaussian: 4.55% beyond 2σ (clamped onto ±2σ), 68.3% within 1σ.
    EXPECT_NEAR(static_cast<double>(at_clip) / kN, 0.0455, 0.005);
    EXPECT_NEAR(static_cast<double>(within_one_sigma) / kN, 0.683, 0.01);
    EXPECT_NEAR(sum / kN, 0.0, 0.05);
}

}  // namespace
}  // namespace mitpar::learner

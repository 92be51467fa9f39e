// The thesis' stochastic friction (App. C.2, Figure C.2): a Gaussian clipped at 2 sigma whose
// width grows with the normal force and mu, drawn afresh for every stick episode, seeded.
#include "host_sim/plant/friction.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace mitpar::plant {
namespace {

constexpr double kKt = 2.0e4;

// The sliding friction force of `episodes` successive contacts pressing with `normal`.
std::vector<double> sliding_forces(const FrictionParams& params, double normal, int episodes,
                                   std::uint64_t seed) {
    Rng rng(seed);
    FrictionState state;
    std::vector<double> out;
    for (int e = 0; e < episodes; ++e) {
        // Lift off, touch down at 0 (a new stick episode: a new draw), then drag 1 in.
        commit_friction(params, state, Surface::kHoleWall, false, 0.0, {}, kKt, rng);
        commit_friction(params, state, Surface::kHoleWall, true, 0.0, {}, kKt, rng);
        const FrictionForce f =
            friction_force(params, state, Surface::kHoleWall, 1.0, normal, kKt, false);
        EXPECT_TRUE(f.slipping);
        out.push_back(std::fabs(f.tangential));
    }
    return out;
}

double spread(const std::vector<double>& v) {
    double mean = 0.0;
    for (double x : v) {
        mean += x / static_cast<double>(v.size());
    }
    double var = 0.0;
    for (double x : v) {
        var += (x - mean) * (x - mean) / static_cast<double>(v.size());
    }
    return std::sqrt(var);
}

TEST(StochasticFriction, VariesWithinTwoSigmaOfMuN) {
    FrictionParams p{0.25, 0.20, true, 0.10};
    for (const double normal : {1.0, 10.0}) {
        const std::vector<double> f = sliding_forces(p, normal, 400, 17);
        const double nominal = p.mu_kinetic * normal;
        double lo = 1e300;
        double hi = -1e300;
        for (double x : f) {
            EXPECT_GE(x, nominal * (1.0 - 2.0 * p.stochastic_sigma) - 1e-12);
            EXPECT_LE(x, nominal * (1.0 + 2.0 * p.stochastic_sigma) + 1e-12);
            lo = std::fmin(lo, x);
            hi = std::fmax(hi, x);
        }
        // It does vary, over most of the clipped range, with a Gaussian's spread: a
        // Gaussian clipped at 2 sigma keeps 0.88 of its sigma.
        EXPECT_GT(hi - lo, 2.5 * p.stochastic_sigma * nominal);
        EXPECT_NEAR(spread(f), 0.88 * p.stochastic_sigma * nominal,
                    0.15 * p.stochastic_sigma * nominal);
    }
}

TEST(StochasticFriction, WidthGrowsWithNormalForceAndMu) {
    FrictionParams p{0.25, 0.20, true, 0.10};
    const double base = spread(sliding_forces(p, 2.0, 400, 5));
    // Same seed, same draws: the width scales exactly with N and with mu.
    EXPECT_NEAR(spread(sliding_forces(p, 6.0, 400, 5)), 3.0 * base, 1e-9);
    FrictionParams rough = p;
    rough.mu_static = 0.5;
    rough.mu_kinetic = 0.4;
    EXPECT_NEAR(spread(sliding_forces(rough, 2.0, 400, 5)), 2.0 * base, 1e-9);
}

TEST(StochasticFriction, ReproducibleFromTheSeedAndOffByDefault) {
    FrictionParams p{0.25, 0.20, true, 0.10};
    EXPECT_EQ(sliding_forces(p, 3.0, 50, 99), sliding_forces(p, 3.0, 50, 99));
    EXPECT_NE(sliding_forces(p, 3.0, 50, 99), sliding_forces(p, 3.0, 50, 100));
    p.stochastic = false;
    for (double x : sliding_forces(p, 3.0, 20, 99)) {
        EXPECT_EQ(x, p.mu_kinetic * 3.0);
    }
}

}  // namespace
}  // namespace mitpar::plant

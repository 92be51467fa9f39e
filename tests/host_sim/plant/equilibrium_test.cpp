// The compliant peg against the hole: sliding laws, stick without creep, wedging (Whitney's
// quasi-static analysis of a compliantly held peg; host_sim/plant/peg_equilibrium.hpp).
#include "host_sim/plant/peg_equilibrium.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/plant/initial_errors.hpp"
#include "host_sim/plant/units.hpp"

namespace mitpar::plant {
namespace {

PegModel model_for(double d, double c, double mu) {
    PegModel m;
    m.peg = {d, 12.0};
    m.hole = {d / (1.0 - c), 12.0, 0.0, 0.0};
    m.friction = {mu, mu, false, 0.0};
    return m;
}

double normal_sum(const PegEquilibrium& eq) {
    double n = 0.0;
    for (int i = 0; i < eq.contacts().count; ++i) {
        const Vec2 f = eq.contact_force(i);
        n += std::fabs(dot(f, eq.contacts().c[i].normal));
    }
    return n;
}

TEST(PegEquilibrium, NoForceWithoutPenetration) {
    PegEquilibrium eq(model_for(2.6, 0.04, 0.3), 1);
    eq.reset({0.0, 1.0, 0.0});
    for (double z = 1.0; z > -3.0; z -= 0.05) {
        const SolveStats st = eq.solve({0.0, z, 0.0});
        EXPECT_TRUE(st.converged);
        const Wrench2 w = eq.contact_wrench({0.0, 0.0});
        EXPECT_EQ(w.fx, 0.0);
        EXPECT_EQ(w.fz, 0.0);
        EXPECT_EQ(w.my, 0.0);
        EXPECT_EQ(eq.mode(), ContactMode::kNone);
    }
}

TEST(PegEquilibrium, OnePointSlidingRatioIsOneOverMu) {
    for (const double mu : {0.1, 0.3}) {
        PegModel m = model_for(2.6, 0.04, mu);
        m.friction.mu_static = mu * 1.25;  // breakaway needs more than sliding
        PegEquilibrium eq(m, 1);
        // Gripper pushes the tip 0.01 in beyond the right wall, top leaning away from it.
        const double x = 0.5 * (m.hole.width - m.peg.width) + 0.01;
        const double tilt = deg_to_rad(-2.0);
        eq.reset({0.0, -1.0, tilt});
        int slipping_samples = 0;
        for (double z = -1.0; z > -1.5; z -= 0.002) {
            ASSERT_TRUE(eq.solve({x, z, tilt}).converged);
            ASSERT_TRUE(eq.contacts().c[1].active);
            ASSERT_EQ(eq.mode(), ContactMode::kOnePoint);
            if (!eq.friction_state(1).slipping) {
                continue;
            }
            const Wrench2 w = eq.contact_wrench({0.0, 0.0});
            EXPECT_NEAR(std::fabs(w.fx / w.fz), 1.0 / mu, 1e-6 / mu);
            ++slipping_samples;
        }
        EXPECT_GT(slipping_samples, 100);
    }
}

TEST(PegEquilibrium, StuckContactDoesNotCreep) {
    PegModel m = model_for(2.6, 0.04, 0.2);
    m.friction.mu_static = 0.3;
    PegEquilibrium eq(m, 1);
    const double x = 0.5 * (m.hole.width - m.peg.width) + 0.01;
    const double tilt = deg_to_rad(-2.0);
    eq.reset({0.0, -1.0, tilt});
    double z = -1.0;
    for (int i = 0; i < 100; ++i) {
        z -= 0.002;
        eq.solve({x, z, tilt});
    }
    ASSERT_TRUE(eq.friction_state(1).slipping);
    // Back off a little: the tangential load drops below mu_s N and the contact sticks.
    z += 1e-5;
    eq.solve({x, z, tilt});
    const Pose2 held = eq.peg_pose();
    ASSERT_FALSE(eq.friction_state(1).slipping);
    for (int i = 0; i < 1000; ++i) {
        eq.solve({x, z, tilt});
    }
    EXPECT_EQ(eq.peg_pose().z, held.z);
    EXPECT_EQ(eq.peg_pose().x, held.x);
}

TEST(PegEquilibrium, TwoPointSlidingFollowsWhitneyLine) {
    // Small angle and clearance: Whitney's analysis neglects terms of order theta/mu.
    const double mu = 0.3;
    PegModel m = model_for(1.0, 0.005, mu);
    m.compliance.ktheta = 1e5;
    PegEquilibrium eq(m, 1);
    const double theta = deg_to_rad(0.4);
    const double r = 0.5 * m.peg.width;
    // Tip's left corner against the left wall, top leaning right (+theta about +Y).
    const double x = -0.5 * (m.hole.width - m.peg.width) - 0.001;
    eq.reset({x, -0.2, theta});
    int samples = 0;
    for (double z = -0.2; z > -1.5; z -= 0.0005) {
        ASSERT_TRUE(eq.solve({x, z, theta}).converged);
        if (eq.mode() != ContactMode::kTwoPoint || !eq.friction_state(0).slipping ||
            !eq.friction_state(3).slipping) {
            continue;
        }
        const Pose2 p = eq.peg_pose();
        const Vec2 corner_b = Rot2::of(p.theta).inverse(eq.contacts().c[3].point - Vec2{p.x, p.z});
        const double lambda = corner_b.z / (2.0 * r * mu);
        // Whitney's signs: applied force on the peg, Fz positive into the hole.
        const Wrench2 w = eq.contact_wrench({p.x, p.z});
        const double fx = -w.fx;
        const double fz = w.fz;
        const double m_tip = w.my;
        const double predicted = -lambda - mu * (1.0 + lambda) * fx / fz;
        const double scale = lambda + mu * (1.0 + lambda) * std::fabs(fx / fz);
        EXPECT_NEAR(m_tip / (r * fz), predicted, 0.05 * scale) << "z=" << z;
        ++samples;
    }
    EXPECT_GT(samples, 50);
}

// Lets go of the peg gradually (the compliance softened 10^5 times in 25 steps) and reports
// whether the contact forces persist: wedged parts hold each other by friction alone.
bool wedged_after_release(PegEquilibrium eq) {
    const double before = normal_sum(eq);
    const Compliance firm = eq.model().compliance;
    for (int k = 1; k <= 25; ++k) {
        const double f = std::pow(10.0, -0.2 * k);
        eq.set_compliance({firm.kx * f, firm.kz * f, firm.ktheta * f, firm.centre});
        eq.solve(eq.gripper_pose());
    }
    return normal_sum(eq) > 0.5 * before;
}

// Lowers a peg tilted theta into the hole until two-point contact plus `extra` inches.
bool wedges(double d, double c, double mu, double theta_deg) {
    PegModel m = model_for(d, c, mu);
    m.compliance.ktheta = 1e6;
    PegEquilibrium eq(m, 1);
    const double theta = deg_to_rad(theta_deg);
    const double x = -0.5 * (m.hole.width - m.peg.width) * 0.5;
    eq.reset({x, 0.2, theta});
    double z = 0.2;
    while (eq.mode() != ContactMode::kTwoPoint && z > -9.0) {
        z -= 0.0005;
        eq.solve({x, z, theta});
    }
    EXPECT_EQ(eq.mode(), ContactMode::kTwoPoint) << theta_deg;
    for (int i = 0; i < 10; ++i) {
        z -= 0.0005;
        eq.solve({x, z, theta});
    }
    return wedged_after_release(eq);
}

TEST(PegEquilibrium, WedgesOnlyAboveClearanceOverMu) {
    // c/mu = 0.005/0.3 = 0.95°: wedged at 3°, free at 0.5°.
    EXPECT_TRUE(wedges(1.0, 0.005, 0.3, 3.0));
    EXPECT_FALSE(wedges(1.0, 0.005, 0.3, 0.5));
    // c/mu = 0.04/0.3 = 7.6°: ±5° errors never wedge.
    for (const double deg : {1.0, 2.5, 4.0, 5.0}) {
        EXPECT_FALSE(wedges(2.6, 0.04, 0.3, deg)) << deg;
    }
}

}  // namespace
}  // namespace mitpar::plant

namespace mitpar::plant {
namespace {

TEST(PegEquilibrium, RandomFiveDegreeErrorsJamButNeverWedge) {
    // Coke can, c = 0.037, mu = 0.3 (c/mu = 7°): lower straight along the NAP whatever the
    // initial errors, check every two-point state by letting go.
    PegModel m = model_for(2.6, 0.037, 0.3);
    m.hole.depth = 6.0;
    int two_point_states = 0;
    for (int seed = 0; seed < 12; ++seed) {
        const InitialErrors e = draw_initial_errors(InitialErrorParams{}, 0.1, 100 + seed);
        PegEquilibrium eq(m, seed);
        eq.reset({e.x, 0.1, e.theta});
        for (double z = 0.1; z > -5.5; z -= 0.01) {
            eq.solve({e.x, z, e.theta});
            const double n = normal_sum(eq);
            if (eq.mode() == ContactMode::kTwoPoint && n > 1.0) {
                ++two_point_states;
                ASSERT_FALSE(wedged_after_release(eq)) << "seed " << seed << " z " << z;
            }
            if (n > 200.0) {
                break;  // jammed: pushing harder only loads it
            }
        }
    }
    EXPECT_GT(two_point_states, 10);
}

}  // namespace
}  // namespace mitpar::plant

namespace mitpar::plant {
namespace {

// Test7's soft wrist tilts the peg in the hole, and pulling it out drags stuck contacts up
// the walls to their static limit, where the stick slope's Newton steps get nowhere. The
// solve must still find where the peg slips, every step, so that it follows the gripper out
// instead of being left behind while the gripper stretches the wrist.
TEST(PegEquilibrium, ASoftWristPegPulledOutFollowsTheGripper) {
    PegModel m;
    m.peg = {2.60, 4.83};
    m.hole = {2.70, 4.0, 0.27, 0.35};
    m.friction = {0.25, 0.20, false, 0.10};
    m.compliance = {5.0, 100.0, 1.0 * 180.0 / kPi, 3.45};  // the test7_wrist preset's
    const double tilt = 4.0 * kPi / 180.0;                 // the hole's; the gripper stays upright
    PegEquilibrium eq(m, 3);
    double x = 0.05;
    double z = 0.3;
    eq.reset({x, z, -tilt});
    // Down the hole, stepping across whenever the side force passes 1 lb, until the bottom
    // pushes back with 10 lb.
    for (int step = 0; step < 20000 && eq.contact_wrench({0.0, 0.0}).fz <= 10.0; ++step) {
        const Wrench2 w = eq.contact_wrench({0.0, 0.0});
        if (std::fabs(w.fx) > 1.0) {
            x += w.fx > 0.0 ? 0.002 : -0.002;
        } else {
            z -= 0.002;
        }
        eq.solve({x, z, -tilt});
    }
    ASSERT_GT(eq.contact_wrench({0.0, 0.0}).fz, 10.0) << "never reached the bottom";
    int unconverged = 0;
    double worst_lag = 0.0;
    for (int step = 0; step < 4000 && eq.mode() != ContactMode::kNone; ++step) {
        z += 0.002;  // 2 in/s, one solve a millisecond
        unconverged += eq.solve({x, z, -tilt}).converged ? 0 : 1;
        worst_lag = std::fmax(worst_lag, std::fabs(eq.peg_pose().z - eq.gripper_pose().z));
    }
    EXPECT_EQ(eq.mode(), ContactMode::kNone) << "still in the hole";
    // Measured: 15 of about 2,100 solves and 0.08 in; with stuck contacts kept stuck, 405
    // and 0.30 in (30 lb on the wrist, pulling the Z axis back).
    EXPECT_LE(unconverged, 20);
    EXPECT_LT(worst_lag, 0.1);  // in: 10 lb of the wrist's 100 lb/in
}

}  // namespace
}  // namespace mitpar::plant

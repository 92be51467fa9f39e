// The §4.1 state-resolution test against analysis and the thesis' Figure 4.1 trend.
#include "host_sim/cli/probe.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "host_sim/cli/probe_command.hpp"
#include "host_sim/plant/presets.hpp"
#include "host_sim/plant/units.hpp"

namespace mitpar::sim {
namespace {

ProbeSample mean_at(double deg) {
    ProbeOptions o;
    o.angle_from_deg = o.angle_to_deg = deg;
    o.repeats = 3;
    const ProbeResult r = run_probe(plant::preset("coke_can"), o);
    ProbeSample m;
    for (const ProbeSample& s : r.results) {
        EXPECT_TRUE(s.reached_limit);
        EXPECT_EQ(s.mode, plant::ContactMode::kOnePoint);
        m.dfx += s.dfx / r.results.size();
        m.dft += s.dft / r.results.size();
        m.fx += s.fx / r.results.size();
        m.ft += s.ft / r.results.size();
    }
    return m;
}

TEST(Probe, Figure41DerivativesScaleWithTanTheta) {
    const ProbeSample one = mean_at(1.0);
    const ProbeSample one_half = mean_at(1.5);
    const double expected = std::tan(plant::deg_to_rad(1.5)) / std::tan(plant::deg_to_rad(1.0));
    EXPECT_NEAR(one_half.dfx / one.dfx, expected, 0.15 * expected);
    EXPECT_NEAR(one_half.dft / one.dft, expected, 0.15 * expected);
    // The thesis' signs: Fx < 0, Ft > 0, dFx/dZ > 0, dFt/dZ < 0 (Z up positive).
    EXPECT_LT(one.fx, 0.0);
    EXPECT_GT(one.ft, 0.0);
    EXPECT_GT(one.dfx, 0.0);
    EXPECT_LT(one.dft, 0.0);
}

// One probe approach at 3°, where two-point contact starts within the stroke (at 1° and
// 1.5° the peg meets the force limit, and the hole's bottom, long before), past the
// sensor's rating and without stick-slip chatter; the derivatives of the one-point steps
// just before the onset and of the two-point steps after it, each averaged over 4 steps.
struct Onset {
    ProbeSample before;
    ProbeSample after;
};

Onset two_point_onset() {
    plant::PlantConfig c = plant::preset("coke_can");
    c.sensor.full_scale = {500, 500, 500, 500, 500, 500};      // see past the rating
    c.model.friction.mu_static = c.model.friction.mu_kinetic;  // no stick-slip chatter
    ProbeOptions o;
    o.angle_from_deg = o.angle_to_deg = 3.0;
    o.repeats = 1;
    o.force_limit = 1e4;
    std::vector<ProbeSample> steps;
    run_probe(c, o, [&](const ProbeSample& s) { steps.push_back(s); });
    size_t onset = 0;
    while (onset < steps.size() && steps[onset].mode != plant::ContactMode::kTwoPoint) {
        ++onset;
    }
    EXPECT_LT(onset + 5, steps.size());
    EXPECT_GE(onset, 5u);
    Onset r;
    if (onset + 5 >= steps.size() || onset < 5) {
        return r;
    }
    for (size_t k = 1; k <= 4; ++k) {
        const ProbeSample& b = steps[onset - k];
        const ProbeSample& a = steps[onset + k];
        EXPECT_EQ(b.mode, plant::ContactMode::kOnePoint);
        EXPECT_EQ(a.mode, plant::ContactMode::kTwoPoint);
        r.before.dfx += b.dfx / 4.0;
        r.before.dft += b.dft / 4.0;
        r.after.dfx += a.dfx / 4.0;
        r.after.dft += a.dft / 4.0;
    }
    return r;
}

// One-point: the tip slides down the inclined wall, dFx/dZ = K tan(theta) > 0. Two-point:
// the peg is trapped laterally, so dFx/dZ collapses ("no longer a valid source of angular
// misalignment information", §2.2) while the moment builds much faster.
//
// Why dFθ/dZ does not reverse here, unlike §2.2's "at the onset of two point contact, the
// value of dFθ/dZ will reverse in sign" (asserted for its contact type in
// tests/host_sim/plant/two_point_onset_test.cpp). In this probe the hole is tilted and the peg
// moves along its own axis, so the first contact is a tip corner on the wall, F1 at L = 3.45
// in below the sensor (which is at the centre of compliance): M_S = -L·F1 turns the peg toward
// the hole's axis, i.e. this single contact already reduces the misalignment. The second
// contact, the mouth corner on the opposite side, F2 at h above the tip, makes
// M_S = -L·F1 + (L - h)·F2, a couple -h·F once F1 ~ F2: going deeper the hole allows less
// tilt, so it turns the peg further the same way and Fθ = Kθ·(θ - θ_gripper) keeps its sign and
// grows (-70.7 -> -265.2 in·lb at 3°). The reversal needs a first contact that increases the
// misalignment: the mouth corner on the side of a tilted peg, M_S = (L - h)·F2.
TEST(Probe, TwoPointOnsetTrapsThePegLaterally) {
    const Onset o = two_point_onset();
    EXPECT_GT(o.before.dfx, 10.0);
    EXPECT_LT(std::fabs(o.after.dfx), 0.5 * o.before.dfx);
    EXPECT_GT(std::fabs(o.after.dft), 2.0 * std::fabs(o.before.dft));
}

TEST(Probe, TableAndCsvOutput) {
    ProbeOptions o;
    o.angle_from_deg = 1.0;
    o.angle_to_deg = 1.5;
    o.repeats = 2;
    const ProbeResult r = run_probe(plant::preset("coke_can"), o);
    ASSERT_EQ(r.results.size(), 4u);
    std::ostringstream table;
    print_probe_table(r, o, table);
    EXPECT_NE(table.str().find("State values for contact at 1.5 degrees"), std::string::npos);
    EXPECT_NE(table.str().find("Suggested state ranges"), std::string::npos);
    std::ostringstream csv;
    print_probe_csv_header(csv);
    print_probe_csv_row("result", r.results[0], csv);
    EXPECT_EQ(csv.str().rfind("kind,angle_deg", 0), 0u);
    EXPECT_NE(csv.str().find("result,1,0,"), std::string::npos);
    // Same seed, same table.
    std::ostringstream again;
    print_probe_table(run_probe(plant::preset("coke_can"), o), o, again);
    EXPECT_EQ(table.str(), again.str());
}

}  // namespace
}  // namespace mitpar::sim

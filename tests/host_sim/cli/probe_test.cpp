// The §4.1 state-resolution test against analysis and the thesis' Figure 4.1 trend.
#include "host_sim/cli/probe.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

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

TEST(Probe, TwoPointOnsetChangesTheDerivatives) {
    plant::PlantConfig c = plant::preset("coke_can");
    c.sensor.full_scale = {5000, 5000, 5000, 5000, 5000, 5000};  // see past the rating
    c.model.friction.mu_static = c.model.friction.mu_kinetic;    // no stick-slip chatter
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
    ASSERT_LT(onset, steps.size());
    ASSERT_GE(onset, 2u);
    const ProbeSample& before = steps[onset - 1];
    ASSERT_EQ(before.mode, plant::ContactMode::kOnePoint);
    double dfx_after = 0.0;
    double dft_after = 0.0;
    for (size_t i = onset + 1; i < onset + 5; ++i) {
        dfx_after += steps[i].dfx / 4.0;
        dft_after += steps[i].dft / 4.0;
    }
    // One-point: the tip slides down the inclined wall, dFx/dZ = K tan(theta) > 0. Two-point:
    // the peg is trapped laterally, so dFx/dZ collapses while the moment builds much faster.
    EXPECT_GT(before.dfx, 10.0);
    EXPECT_LT(std::fabs(dfx_after), 0.5 * before.dfx);
    EXPECT_GT(std::fabs(dft_after), 2.0 * std::fabs(before.dft));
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

// The §4.1 state-resolution test through the simulated cell (the learner's `probe` driving the
// servo and taking force_io's settled measurements) against the thesis' Figure 4.1 trends.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <vector>

#include "host_sim/cell/cell_probe.hpp"
#include "host_sim/cli/figure_4_1.hpp"
#include "host_sim/cli/figure_4_1_comparison.hpp"
#include "host_sim/cli/probe_command.hpp"
#include "host_sim/plant/presets.hpp"
#include "host_sim/plant/units.hpp"

namespace mitpar::sim {
namespace {

using cell::ProbeOptions;
using cell::ProbeResult;
using cell::ProbeSample;

ProbeOptions options(double from, double to, double step, int repeats) {
    ProbeOptions o;
    o.angle_from_deg = from;
    o.angle_to_deg = to;
    o.angle_step_deg = step;
    o.repeats = repeats;
    return o;
}

// One approach: the learner's step records, then its result.
struct Approach {
    std::vector<ProbeSample> steps;
    ProbeSample result;
};

struct ProbeRun {
    ProbeResult result;
    std::vector<Approach> approaches;
};

ProbeRun probe(const ProbeOptions& o) {
    ProbeRun run;
    Approach current;
    run.result = cell::run_cell_probe(plant::preset("coke_can"), o, [&](const ProbeSample& s) {
        if (s.outcome == protocol::ProbeOutcome::kStep) {
            current.steps.push_back(s);
            return;
        }
        current.result = s;
        run.approaches.push_back(current);
        current = {};
    });
    EXPECT_EQ(run.approaches.size(), run.result.results.size());
    return run;
}

struct AtAngle {
    std::vector<double> fx, ft;    // at the limit
    std::vector<double> dfx, dft;  // over the first increment wholly in one-point contact
};

// The step after the first one in contact: its increment starts and ends touching the wall.
// Null if the approach reached the limit first.
const ProbeSample* first_whole_contact_step(const Approach& a) {
    for (std::size_t i = 1; i < a.steps.size(); ++i) {
        if (a.steps[i - 1].mode == plant::ContactMode::kOnePoint) {
            return a.steps[i].mode == plant::ContactMode::kOnePoint ? &a.steps[i] : nullptr;
        }
    }
    return nullptr;
}

// The thesis' trends through the whole cell. The contact stiffness, dF/dZ = K tan(theta) of
// the tip sliding down the inclined wall, is read from the learner's first step wholly in
// one-point contact, at a moment well under the limit, where nothing but the wall's slope
// sets it (the limit step's own is the next test's).
TEST(Probe, Figure41TrendsThroughTheCell) {
    const ProbeRun run = probe(options(1.0, 1.5, 0.5, 3));
    ASSERT_EQ(run.approaches.size(), 6u);
    AtAngle at[2];
    for (const Approach& a : run.approaches) {
        const ProbeSample& r = a.result;
        SCOPED_TRACE(testing::Message() << r.angle_deg << " deg, repeat " << r.repeat);
        EXPECT_TRUE(r.reached_limit());
        EXPECT_EQ(r.mode, plant::ContactMode::kOnePoint);
        // The thesis' signs: Fx < 0, Ft > 0, dFx/dZ > 0, dFt/dZ < 0 (Z up positive).
        EXPECT_LT(r.fx, 0.0);
        EXPECT_GT(r.ft, 0.0);
        EXPECT_GT(r.dfx, 0.0);
        EXPECT_LT(r.dft, 0.0);
        // A side force at the tip, 3.45 in under the sensor: Fθ ≈ -3.45 in · Fx (friction
        // along the wall moves it a little).
        EXPECT_GT(r.ft / r.fx, -4.0);
        EXPECT_LT(r.ft / r.fx, -3.0);
        AtAngle& here = at[r.angle_deg < 1.25 ? 0 : 1];
        here.fx.push_back(r.fx);
        here.ft.push_back(r.ft);
        if (const ProbeSample* whole = first_whole_contact_step(a)) {
            here.dfx.push_back(whole->dfx);
            here.dft.push_back(whole->dft);
        }
    }
    for (const AtAngle& a : at) {
        ASSERT_EQ(a.dfx.size(), 3u);
        // No more scattered than Figure 4.1's own (bimodal) 1° data: sd 18% of the mean.
        const MeanSd fx = mean_sd(a.fx);
        const MeanSd ft = mean_sd(a.ft);
        EXPECT_LT(fx.sd, 0.2 * std::fabs(fx.mean));
        EXPECT_LT(ft.sd, 0.2 * std::fabs(ft.mean));
        // The lever about 3.45 in; the table's rest a count either way near the limit moves
        // the contact along the wall: about -3.3 in one rest, -3.8 in the other, and three
        // approaches may all find the same one.
        EXPECT_NEAR(ft.mean / fx.mean, -3.45, 0.4);
    }
    // One-point: the tip slides down the inclined wall, dF/dZ = K tan(theta).
    const double expected = std::tan(plant::deg_to_rad(1.5)) / std::tan(plant::deg_to_rad(1.0));
    const double dfx_ratio = mean_sd(at[1].dfx).mean / mean_sd(at[0].dfx).mean;
    const double dft_ratio = mean_sd(at[1].dft).mean / mean_sd(at[0].dft).mean;
    EXPECT_NEAR(dfx_ratio, expected, 0.15 * expected);
    EXPECT_NEAR(dft_ratio, expected, 0.15 * expected);
    // The magnitudes of Figure 4.1 (1°: 5.9..7.6 lb/in and -20.6..-25.8 in·lb/in).
    EXPECT_GT(mean_sd(at[0].dfx).mean, 5.0);
    EXPECT_LT(mean_sd(at[0].dfx).mean, 9.0);
    EXPECT_LT(mean_sd(at[0].dft).mean, -18.0);
    EXPECT_GT(mean_sd(at[0].dft).mean, -30.0);
}

// Figure 4.1's 1.5° derivatives scatter by 0.23 lb/in: the table under the hole held still
// under the contact. The contact's moment about the table's axis grows with every increment;
// a table that gives a count in the last one (its stiction broken) turns the wall away from
// the peg, that increment's dF/dZ falls to 60-80% of the one before, and the 1.5° mean
// sinks towards the 1° one by the share of approaches in which it gave.
TEST(Probe, TheTableHoldsTheHoleSoTheLimitStepKeepsFigure41sRatioAndSpread) {
    const ProbeRun run = probe(options(1.0, 1.5, 0.5, 10));
    ASSERT_EQ(run.approaches.size(), 20u);
    const double count = 2.0 * std::acos(-1.0) / 60000.0;  // the table's encoder, rad
    std::vector<double> dfx[2];
    for (const Approach& a : run.approaches) {
        SCOPED_TRACE(testing::Message()
                     << a.result.angle_deg << " deg, repeat " << a.result.repeat);
        ASSERT_TRUE(a.result.reached_limit());
        ASSERT_FALSE(a.steps.empty());
        EXPECT_NEAR(a.result.theta, a.steps.front().theta, 0.5 * count);
        dfx[a.result.angle_deg < 1.25 ? 0 : 1].push_back(a.result.dfx);
    }
    const MeanSd one = mean_sd(dfx[0]);
    const MeanSd one_and_a_half = mean_sd(dfx[1]);
    const double expected = std::tan(plant::deg_to_rad(1.5)) / std::tan(plant::deg_to_rad(1.0));
    EXPECT_NEAR(one_and_a_half.mean / one.mean, expected, 0.1 * expected);
    // No more scattered than twice Figure 4.1's own.
    const auto figure_sd = [](double deg) {
        std::vector<double> v;
        for (const Figure41Row& row : figure_4_1(deg)) {
            v.push_back(row[3]);
        }
        return mean_sd(v).sd;
    };
    EXPECT_LE(one.sd, 2.0 * figure_sd(1.0));
    EXPECT_LE(one_and_a_half.sd, 2.0 * figure_sd(1.5));
}

// dF/dZ = K tan(theta): the steeper the wall, the larger the mean at the limit, over the
// whole §4.1 range.
TEST(Probe, TheLimitStepsDerivativeGrowsWithTheTilt) {
    const ProbeRun run = probe(options(1.0, 5.0, 0.5, 10));
    std::map<double, std::vector<double>> dfx;
    for (const Approach& a : run.approaches) {
        ASSERT_TRUE(a.result.reached_limit()) << a.result.angle_deg;
        dfx[a.result.angle_deg].push_back(a.result.dfx);
    }
    ASSERT_EQ(dfx.size(), 9u);
    double previous = 0.0;
    for (const auto& [deg, values] : dfx) {
        const double mean = mean_sd(values).mean;
        EXPECT_GT(mean, previous) << deg << " deg";
        previous = mean;
    }
}

TEST(Probe, TableCsvAndTraceComeFromTheCellAndTheSeedAlone) {
    // 1.5° and 5°: the steepest hole is presented (clear of the peg) as well.
    const ProbeOptions o = options(1.5, 5.0, 3.5, 1);
    const ProbeRun run = probe(o);
    ASSERT_EQ(run.result.results.size(), 2u);
    EXPECT_GT(run.result.sim_seconds, 0.0);
    for (const Approach& a : run.approaches) {
        EXPECT_TRUE(a.result.reached_limit()) << a.result.angle_deg;
        // One step record per increment, from the start pose down by increment each.
        ASSERT_EQ(a.steps.size(), a.result.step);
        for (std::size_t i = 0; i < a.steps.size(); ++i) {
            EXPECT_EQ(a.steps[i].step, i);
            if (i > 0) {
                EXPECT_NEAR(a.steps[i - 1].z - a.steps[i].z, o.increment, 0.003);
            }
        }
    }
    EXPECT_GT(run.approaches[1].result.dfx, run.approaches[0].result.dfx);

    std::ostringstream table;
    print_probe_table(run.result, o, table);
    EXPECT_NE(table.str().find("State values for contact at 1.5 degrees"), std::string::npos);
    EXPECT_NE(table.str().find("State values for contact at 5.0 degrees"), std::string::npos);
    EXPECT_NE(table.str().find("Figure 4.1 mean"), std::string::npos);
    EXPECT_NE(table.str().find("Suggested state ranges"), std::string::npos);
    std::ostringstream csv;
    print_probe_csv_header(csv);
    print_probe_csv_row("result", run.result.results[0], csv);
    EXPECT_EQ(csv.str().rfind("kind,angle_deg", 0), 0u);
    EXPECT_NE(csv.str().find("result,1.5,0,"), std::string::npos);
    EXPECT_NE(csv.str().find(",one-point,1,"), std::string::npos);

    // Same seed, same table; another seed, other numbers.
    std::ostringstream again;
    print_probe_table(probe(o).result, o, again);
    EXPECT_EQ(table.str(), again.str());
    ProbeOptions other = o;
    other.seed = 2;
    std::ostringstream different;
    print_probe_table(probe(other).result, o, different);
    EXPECT_NE(table.str(), different.str());
}

TEST(Probe, TheTableNamesApproachesWithoutAResultAndLeavesThemOutOfItsStatistics) {
    ProbeResult r;
    ProbeSample reached;
    reached.angle_deg = 2.0;
    reached.fx = -0.6;
    reached.ft = 2.1;
    reached.mode = plant::ContactMode::kOnePoint;
    reached.outcome = protocol::ProbeOutcome::kReachedLimit;
    ProbeSample aborted = reached;
    aborted.repeat = 1;
    aborted.fx = -5.0;
    aborted.outcome = protocol::ProbeOutcome::kAborted;
    aborted.reason = protocol::AssemblyReason::kForceOverload;
    ProbeSample gave_up = reached;
    gave_up.repeat = 2;
    gave_up.fx = 0.0;
    gave_up.mode = plant::ContactMode::kNone;
    gave_up.outcome = protocol::ProbeOutcome::kGaveUp;
    r.results = {reached, aborted, gave_up};
    std::ostringstream table;
    print_probe_table(r, ProbeOptions{}, table);
    const std::string text = table.str();
    EXPECT_NE(text.find("one-point (aborted: force overload)"), std::string::npos) << text;
    EXPECT_NE(text.find("none (gave up)"), std::string::npos) << text;
    EXPECT_NE(text.find("   -0.600000    0.000000    2.100000"), std::string::npos) << text;
    EXPECT_NE(text.find("Fx: range [-0.6000, -0.6000], worst sd 0.0000"), std::string::npos)
        << text;
    EXPECT_EQ(text.find("Figure 4.1 mean"), std::string::npos);  // none at 2°
}

}  // namespace
}  // namespace mitpar::sim

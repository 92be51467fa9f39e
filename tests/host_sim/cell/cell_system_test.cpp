// The system test: the basic experiment on the whole simulated cell (three firmware
// images, drivers, device models, plant) learns. One fixed seed, generous bounds;
// the 10-seed figures are the benchmark's (README). Built and run optimised (the `system`
// label, ./mitpar test): under the sanitizers the 150 assemblies take minutes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/host_sim/cell/series_run.hpp"

namespace mitpar::cell {
namespace {

using series_run::basic_plan;
using series_run::pi1_column;
using series_run::run_to;
using series_run::SeriesRun;
using series_run::slurp;

TEST(CellSystem, BasicExperimentLearnsToInsert) {
    const SeriesRun run = run_to(basic_plan(150, 1), "system");
    ASSERT_TRUE(run.outcome.completed) << run.outcome.error;
    ASSERT_TRUE(run.summary.success_rate_after_50.has_value());
    ASSERT_TRUE(run.summary.pi1_after_50.has_value());
    EXPECT_GE(*run.summary.success_rate_after_50, 0.9);
    EXPECT_GE(*run.summary.pi1_after_50, 0.6);
    EXPECT_GT(run.summary.distinct_states, 20u);
    EXPECT_LE(run.summary.distinct_states, 600u);

    // Learning, not luck: the windows inside the 30-assembly no-learning baseline do
    // markedly worse than the later ones.
    const std::vector<double> pi1 = pi1_column(slurp(run.dir / "assemblies.csv"));
    ASSERT_GE(pi1.size(), 150u);
    double baseline = 0.0;
    int windows = 0;
    for (std::size_t i = 0; i < 10; ++i) {
        if (pi1[i] >= 0.0) {
            baseline += pi1[i];
            ++windows;
        }
    }
    ASSERT_GT(windows, 0);
    baseline /= windows;
    EXPECT_LT(baseline + 0.15, *run.summary.pi1_after_50) << "baseline PI1 " << baseline;
}

}  // namespace
}  // namespace mitpar::cell

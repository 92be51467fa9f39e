// What merge makes of hand-made series folders: the order it reads them in, sweep.csv,
// sweep_timing.csv and the sweep.md table (means and ranges worked out by hand below).
#include <gtest/gtest.h>

#include <sstream>

#include "host_sim/sweep/sweep_contents.hpp"
#include "host_sim/sweep/sweep_csv.hpp"
#include "host_sim/sweep/sweep_error.hpp"
#include "host_sim/sweep/sweep_table.hpp"
#include "tests/host_sim/sweep/hand_made_sweep.hpp"

namespace mitpar::sweep {
namespace {

namespace fs = std::filesystem;
using testing::HandSummary;
using testing::point;
using testing::write_finished_series;

// basic seeds 1-3 and basic with learner.force_limit=2.5 seed 1 (written out of order).
fs::path basic_with_an_override() {
    const fs::path dir = testing::fresh_dir("merge_override");
    write_finished_series(dir, point("basic", 1, {{"learner.force_limit", "2.5"}}),
                          {true, 0.9, 0.7, 90, 4.0, 2.0});
    write_finished_series(dir, point("basic", 3), {false, 0.98, std::nullopt, 131, 7.5, 3.0});
    write_finished_series(dir, point("basic", 1), {true, 0.96, 0.8, 100, 5.0, 4.0});
    write_finished_series(dir, point("basic", 2), {true, 1.0, 0.9, 120, 6.0, 5.0});
    fs::create_directories(dir / "basic_seed4");  // a series not finished
    std::ofstream(dir / "sweep.csv") << "an earlier merge's file\n";
    return dir;
}

TEST(SweepMerge, ReadsFinishedSeriesInOrderAndNamesTheUnfinished) {
    const fs::path dir = basic_with_an_override();
    const SweepContents c = read_sweep(dir);
    ASSERT_EQ(c.series.size(), 4u);
    EXPECT_EQ(c.series[0].folder, "basic_seed1");
    EXPECT_EQ(c.series[1].folder, "basic_seed2");
    EXPECT_EQ(c.series[2].folder, "basic_seed3");
    EXPECT_EQ(c.series[3].folder, "basic+learner.force_limit=2.5_seed1");
    EXPECT_EQ(c.unfinished, (std::vector<std::string>{"basic_seed4"}));
    EXPECT_EQ(c.series[1].number("pi1_after_50"), 0.9);
    EXPECT_FALSE(c.series[2].number("pi1_after_50"));
    fs::remove_all(dir);
}

TEST(SweepMerge, OrderByExperimentTableThenValuesThenSeeds) {
    const fs::path dir = testing::fresh_dir("merge_order");
    const HandSummary h{true, 1.0, 1.0, 1, 1.0, 1.0};
    write_finished_series(dir, point("low-clearance", 1), h);
    write_finished_series(dir, point("basic", 10, {{"learner.force_limit", "10"}}), h);
    write_finished_series(dir, point("basic", 2, {{"learner.force_limit", "2.5"}}), h);
    write_finished_series(dir, point("basic", 10, {{"learner.force_limit", "2.5"}}), h);
    write_finished_series(dir, point("hysteresis", 1), h);
    std::vector<std::string> order;
    for (const MergedSeries& s : read_sweep(dir).series) {
        order.push_back(s.folder);
    }
    EXPECT_EQ(order, (std::vector<std::string>{"basic+learner.force_limit=2.5_seed2",
                                               "basic+learner.force_limit=2.5_seed10",
                                               "basic+learner.force_limit=10_seed10",
                                               "hysteresis_seed1", "low-clearance_seed1"}));
    fs::remove_all(dir);
}

TEST(SweepMerge, SweepCsvHasTheParametersAndEverySummaryFieldButTheTiming) {
    const fs::path dir = basic_with_an_override();
    const SweepContents c = read_sweep(dir);
    std::ostringstream csv, timing;
    write_sweep_csv(c, csv);
    write_sweep_timing_csv(c, timing);
    EXPECT_EQ(
        csv.str(),
        "series,experiment,override,seed,planned_assemblies,completed,error,assemblies,"
        "success_rate,success_rate_after_50,converged_at,learning_assemblies_to_pi1_0_8,"
        "learning_assemblies_to_pi1_0_9,coverage_visits_90,visits_per_assembly,"
        "pi1_after_50,distinct_states,"
        "state_visits,states_first_seen_in_first_20,median_branch_points_last_50,"
        "sim_seconds\n"
        "basic_seed1,basic,,1,150,true,,150,,0.96,,,,,,0.8,100,0,,5.0,100.0\n"
        "basic_seed2,basic,,2,150,true,,150,,1.0,,,,,,0.9,120,0,,6.0,100.0\n"
        "basic_seed3,basic,,3,150,false,the learner stopped,150,,0.98,,,,,,,131,0,,7.5,100.0\n"
        "basic+learner.force_limit=2.5_seed1,basic,learner.force_limit=2.5,1,150,true,,150,"
        ",0.9,,,,,,0.7,90,0,,4.0,100.0\n");
    EXPECT_EQ(timing.str(),
              "series,wall_seconds,speedup\n"
              "basic_seed1,4.0,25.0\n"
              "basic_seed2,5.0,20.0\n"
              "basic_seed3,3.0,33.333333\n"
              "basic+learner.force_limit=2.5_seed1,2.0,50.0\n");
    fs::remove_all(dir);
}

TEST(SweepMerge, TheTableHasMeansAndRangesOverTheSeeds) {
    const fs::path dir = basic_with_an_override();
    std::ostringstream md;
    write_sweep_table(read_sweep(dir), md);
    // basic: success (0.96 + 1.0 + 0.98) / 3 = 0.98; PI1 (0.8 + 0.9) / 2 = 0.85, seed 3 null;
    // states (100 + 120 + 131) / 3 = 117; median branch points (5 + 6 + 7.5) / 3 = 6.17;
    // seed 3 stopped early: 2 of 3 ran to the end. The override: one seed, no range.
    EXPECT_EQ(md.str(),
              "4 series: 1 experiment in 2 settings, seeds 1-3, 150 assemblies each (mean over "
              "the seeds, the range in brackets; `ran to the end`: series that finished every "
              "planned assembly).\n"
              "\n"
              "| experiment | override | ran to the end | success after 50 | PI1 after 50 | "
              "distinct states | median branch points, last 50 | thesis |\n"
              "|---|---|---|---|---|---|---|---|\n"
              "| `basic` |  | 2/3 | 0.98 (0.96-1.00) | 0.85 (0.80-0.90; 2 of 3) | 117 (100-131) | "
              "6.2 (5.0-7.5) | converges (Figures 4.2-4.4); about 300 states over 200 "
              "assemblies |\n"
              "| `basic` | `learner.force_limit=2.5` | 1/1 | 0.90 | 0.70 | 90 | 4.0 | converges "
              "(Figures 4.2-4.4); about 300 states over 200 assemblies |\n");
    fs::remove_all(dir);
}

TEST(SweepMerge, WithoutOverridesNoOverrideColumn) {
    const fs::path dir = testing::fresh_dir("merge_plain");
    write_finished_series(dir, point("low-clearance", 1), {true, 0.5, 0.8, 140, 5.5, 1.0});
    write_finished_series(dir, point("hysteresis", 1),
                          {true, std::nullopt, std::nullopt, 100, std::nullopt, 1.0});
    std::ostringstream md;
    write_sweep_table(read_sweep(dir), md);
    EXPECT_EQ(md.str(),
              "2 series: 2 experiments, seeds 1, 150 assemblies each (mean over the seeds, the "
              "range in brackets; `ran to the end`: series that finished every planned "
              "assembly).\n"
              "\n"
              "| experiment | ran to the end | success after 50 | PI1 after 50 | distinct states | "
              "median branch points, last 50 | thesis |\n"
              "|---|---|---|---|---|---|---|\n"
              "| `hysteresis` | 1/1 | n/a | n/a | 100 | n/a | slower convergence per assembly |\n"
              "| `low-clearance` | 1/1 | 0.50 | 0.80 | 140 | 5.5 | poor: sensor overloads near "
              "the bottom |\n");
    fs::remove_all(dir);
}

TEST(SweepMerge, AnUnreadableSummaryIsNamed) {
    const fs::path dir = testing::fresh_dir("merge_bad");
    write_finished_series(dir, point("basic", 1), {});
    std::ofstream(dir / "basic_seed1" / "summary.json") << "{\"assemblies\": ";
    try {
        read_sweep(dir);
        FAIL() << "no error";
    } catch (const SweepError& e) {
        EXPECT_NE(std::string(e.what()).find((dir / "basic_seed1" / "summary.json").string() +
                                             ": not JSON"),
                  std::string::npos)
            << e.what();
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace mitpar::sweep

// The grid: its order, folder names and each series' plan, and the run config's errors
// naming the sweep file's line or the flag.
#include "host_sim/sweep/sweep_grid.hpp"

#include <gtest/gtest.h>

#include "host_sim/series/make_plan.hpp"
#include "host_sim/sweep/sweep_error.hpp"

namespace mitpar::sweep {
namespace {

SweepFlags flags(const std::string& experiments, const std::string& seeds,
                 std::vector<std::string> vary = {}) {
    SweepFlags f;
    f.experiments = experiments;
    f.seeds = seeds;
    f.vary = std::move(vary);
    return f;
}

std::string error_of(const std::optional<SweepFile>& file, const SweepFlags& f) {
    try {
        expand_grid(make_sweep_spec(file, f));
    } catch (const std::exception& e) {  // SweepError, plant::ConfigError
        return e.what();
    }
    return "no error";
}

const series::SeriesPhase& learning(const SweepPoint& p) {
    for (const series::SeriesPhase& phase : p.plan.phases) {
        if (phase.name == "learning") {
            return phase;
        }
    }
    throw std::logic_error("no learning phase");
}

TEST(SweepGrid, ExperimentsThenCombinationsThenSeeds) {
    SweepFlags f = flags("basic,hysteresis", "1-2",
                         {"learner.force_limit=2.0,2.5", "learner.increment_x=0.01,0.02"});
    f.assemblies = 40;
    const std::vector<SweepPoint> grid = expand_grid(make_sweep_spec(std::nullopt, f));
    ASSERT_EQ(grid.size(), 16u);
    for (std::size_t i = 0; i < grid.size(); ++i) {
        EXPECT_EQ(grid[i].index, i);
    }
    EXPECT_EQ(grid[0].folder, "basic+learner.force_limit=2.0+learner.increment_x=0.01_seed1");
    EXPECT_EQ(grid[1].folder, "basic+learner.force_limit=2.0+learner.increment_x=0.01_seed2");
    EXPECT_EQ(grid[2].folder, "basic+learner.force_limit=2.0+learner.increment_x=0.02_seed1");
    EXPECT_EQ(grid[4].folder, "basic+learner.force_limit=2.5+learner.increment_x=0.01_seed1");
    EXPECT_EQ(grid[8].folder, "hysteresis+learner.force_limit=2.0+learner.increment_x=0.01_seed1");
    EXPECT_EQ(grid[4].group, "basic+learner.force_limit=2.5+learner.increment_x=0.01");

    const SweepPoint& p = grid[7];  // basic, 2.5, 0.02, seed 2
    EXPECT_EQ(p.parameters.experiment, "basic");
    EXPECT_EQ(p.parameters.seed, 2u);
    EXPECT_EQ(p.parameters.assemblies, 40u);
    EXPECT_EQ(p.parameters.overrides,
              (std::vector<std::pair<std::string, std::string>>{{"learner.force_limit", "2.5"},
                                                                {"learner.increment_x", "0.02"}}));
    EXPECT_EQ(p.plan.experiment, "basic learner.force_limit=2.5 learner.increment_x=0.02");
    EXPECT_EQ(p.plan.seed, 2u);
    EXPECT_EQ(p.plan.total_assemblies(), 40u);
    EXPECT_DOUBLE_EQ(learning(p).learner.force_limit, 2.5);
    EXPECT_DOUBLE_EQ(learning(p).learner.increment_x, 0.02);
    EXPECT_TRUE(learning(grid[8]).learner.hysteresis);
}

TEST(SweepGrid, APlainSeriesIsTheRunCommandsPlan) {
    SweepFlags f = flags("bold-move", "7");
    f.assemblies = 120;
    const std::vector<SweepPoint> grid = expand_grid(make_sweep_spec(std::nullopt, f));
    ASSERT_EQ(grid.size(), 1u);
    EXPECT_EQ(grid[0].folder, "bold-move_seed7");
    const series::SeriesPlan run = series::make_plan(
        series::run_config_for(series::find_experiment("bold-move")), {120u, 7u, std::nullopt});
    const series::SeriesPlan& sweep = grid[0].plan;
    EXPECT_EQ(sweep.experiment, run.experiment);
    EXPECT_EQ(sweep.seed, run.seed);
    EXPECT_EQ(sweep.service.seed, run.service.seed);
    EXPECT_EQ(sweep.plant.name, run.plant.name);
    ASSERT_EQ(sweep.phases.size(), run.phases.size());
    for (std::size_t i = 0; i < run.phases.size(); ++i) {
        EXPECT_EQ(sweep.phases[i].name, run.phases[i].name);
        EXPECT_EQ(sweep.phases[i].assemblies, run.phases[i].assemblies);
        EXPECT_EQ(sweep.phases[i].learner.bold_move, run.phases[i].learner.bold_move);
        EXPECT_DOUBLE_EQ(sweep.phases[i].learner.force_limit, run.phases[i].learner.force_limit);
        EXPECT_DOUBLE_EQ(sweep.phases[i].learner.x_theta_coupling,
                         run.phases[i].learner.x_theta_coupling);
    }
}

TEST(SweepGrid, TheFilesSharedKeysApplyToEverySeries) {
    const SweepFile file{"sweep.toml",
                         "seeds = \"1\"\n"
                         "assemblies = 12\n"
                         "baseline = 2\n"
                         "[learner]\n"
                         "increment_x = 0.03\n"
                         "[plant]\n"
                         "friction.mu_static = 0.4\n"
                         "[vary]\n"
                         "learner.force_limit = [2.0, 2.5]\n"};
    const std::vector<SweepPoint> grid = expand_grid(make_sweep_spec(file, flags("basic", "")));
    ASSERT_EQ(grid.size(), 2u);
    for (const SweepPoint& p : grid) {
        EXPECT_EQ(p.plan.total_assemblies(), 12u);
        EXPECT_EQ(p.plan.phases.at(0).name, "baseline");
        EXPECT_EQ(p.plan.phases.at(0).assemblies, 2u);
        EXPECT_DOUBLE_EQ(learning(p).learner.increment_x, 0.03);
        EXPECT_DOUBLE_EQ(p.plan.plant.model.friction.mu_static, 0.4);
    }
    EXPECT_DOUBLE_EQ(learning(grid[1]).learner.force_limit, 2.5);
    // A changed setting is another series: the settings the marker records differ.
    EXPECT_NE(grid[0].settings, grid[1].settings);
    EXPECT_NE(grid[0].settings.find("phases: baseline 2, learning 10"), std::string::npos);
    SweepFile changed = file;
    changed.text.replace(changed.text.find("0.03"), 4, "0.04");
    EXPECT_NE(expand_grid(make_sweep_spec(changed, flags("basic", "")))[0].settings,
              grid[0].settings);
}

TEST(SweepGrid, TheRunConfigsErrorsNameTheFilesLineOrTheFlag) {
    EXPECT_EQ(error_of(SweepFile{"sweep.toml", "seeds = 1\n[vary]\nlearner.force_limt = [2]\n"},
                       flags("basic", "")),
              "sweep.toml:3:23: unknown key 'learner.force_limt'");
    EXPECT_EQ(error_of(SweepFile{"sweep.toml",
                                 "seeds = 1\n[vary]\nplant.friction.mu_static = "
                                 "[0.3, 4]\n"},
                       flags("basic", "")),
              "sweep.toml:3:34: key 'friction.mu_static': value 4 out of range [0, 2]");
    EXPECT_EQ(error_of(SweepFile{"sweep.toml", "seeds = 1\nlearning_before_bold = 20\n"},
                       flags("basic", "")),
              "sweep.toml:2:24: key 'learning_before_bold': only for experiment 'bold-move'");
    EXPECT_EQ(error_of(std::nullopt, flags("basic", "1", {"learner.force_limit=2,300"})),
              "--vary learner.force_limit=300: key 'learner.force_limit': value 300 out of "
              "range: expected a number in [0.01, 100]");
    EXPECT_EQ(error_of(std::nullopt, flags("basic", "1", {"learner.hysteresis=maybe"})),
              "--vary learner.hysteresis=maybe: key 'learner.hysteresis': expected on or off "
              "(1/0, true/false, yes/no)");
    EXPECT_EQ(error_of(std::nullopt, flags("basic", "1", {"learner.nap=1"})),
              "--vary learner.nap=1: unknown key 'learner.nap'");
    EXPECT_EQ(error_of(std::nullopt, flags("basic", "1", {"repeats=1"})),
              "--vary repeats=1: unknown key 'repeats'");
    SweepFlags short_series = flags("basic", "1");
    short_series.assemblies = 3;
    EXPECT_EQ(error_of(std::nullopt, short_series),
              "experiment 'basic': 3 assemblies do not hold 30 baseline (set the baseline with "
              "--baseline or the config's 'baseline')");
}

TEST(SweepGrid, LabelsAndGroupNames) {
    EXPECT_EQ(override_label("basic", {}), "basic");
    EXPECT_EQ(override_label("basic", {{"learner.state_set", "full7"}}),
              "basic learner.state_set=full7");
    EXPECT_EQ(group_name("basic", {{"plant.preset", "a b/c"}}), "basic+plant.preset=a-b-c");
}

}  // namespace
}  // namespace mitpar::sweep

// The named experiments of chapter 4 and the phases they make.
#include "host_sim/series/experiments.hpp"

#include <gtest/gtest.h>

#include "host_sim/plant/presets.hpp"
#include "host_sim/series/make_plan.hpp"

namespace mitpar::series {
namespace {

TEST(Experiments, EveryIssueNameResolvesWithAValidConfig) {
    const std::vector<std::string> expected = {
        "basic",           "flexible-range", "hysteresis", "force-states", "derivative-states",
        "compliant-wrist", "two-levels",     "bold-move",  "low-clearance"};
    EXPECT_EQ(experiment_names(), expected);
    for (const std::string& name : expected) {
        const Experiment& e = find_experiment(name);
        EXPECT_EQ(e.name, name);
        EXPECT_FALSE(e.thesis.empty()) << name;
        EXPECT_EQ(learner::validate(e.learner), learner::ConfigField::kNone) << name;
        EXPECT_NO_THROW(plant::preset(e.plant_preset)) << name;
    }
}

TEST(Experiments, UnknownNameListsTheValidOnes) {
    try {
        find_experiment("test11");
        FAIL() << "no throw";
    } catch (const UnknownExperiment& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("'test11'"), std::string::npos);
        for (const std::string& name : experiment_names()) {
            EXPECT_NE(what.find(name), std::string::npos) << name;
        }
    }
}

TEST(Experiments, SettingsFromTheThesis) {
    EXPECT_EQ(find_experiment("basic").baseline, 30u);  // §4.2
    EXPECT_TRUE(find_experiment("flexible-range").learner.flexible_range);
    const auto& h = find_experiment("hysteresis").learner;  // §4.3.3: 2 and 0.5
    EXPECT_TRUE(h.hysteresis);
    EXPECT_DOUBLE_EQ(h.force_limit, 2.0);
    EXPECT_DOUBLE_EQ(h.lower_force_limit, 0.5);
    EXPECT_EQ(find_experiment("force-states").learner.state_set, learner::StateSet::kTest5);
    EXPECT_EQ(find_experiment("derivative-states").learner.state_set, learner::StateSet::kTest6);
    EXPECT_EQ(find_experiment("compliant-wrist").plant_preset, "test7_wrist");
    EXPECT_DOUBLE_EQ(find_experiment("compliant-wrist").learner.increment_z, 0.200);
    for (const auto& r : find_experiment("two-levels").learner.ranges) {
        EXPECT_EQ(r.levels, 2);
    }
    EXPECT_EQ(find_experiment("low-clearance").plant_preset, "steel_peg");
}

TEST(Experiments, BasicHasABaselineThatNeitherConsultsNorStores) {
    const SeriesPlan plan = make_plan(run_config_for(find_experiment("basic")), {});
    EXPECT_EQ(plan.total_assemblies(), kDefaultAssemblies);
    ASSERT_EQ(plan.phases.size(), 2u);
    EXPECT_EQ(plan.phases[0].name, "baseline");
    EXPECT_EQ(plan.phases[0].assemblies, 30u);
    EXPECT_FALSE(plan.phases[0].learner.use_experience);
    EXPECT_FALSE(plan.phases[0].store_moves);
    EXPECT_EQ(plan.phases[1].assemblies, 120u);
    EXPECT_TRUE(plan.phases[1].learner.use_experience);
    EXPECT_TRUE(plan.phases[1].store_moves);
}

TEST(Experiments, BaselineOverrideAndNone) {
    const RunConfig run = run_config_for(find_experiment("basic"));
    const SeriesPlan none = make_plan(run, {40, 9, 0});
    ASSERT_EQ(none.phases.size(), 1u);
    EXPECT_EQ(none.phases[0].assemblies, 40u);
    EXPECT_EQ(none.seed, 9u);
    EXPECT_EQ(none.service.seed, 9u);
    EXPECT_THROW(make_plan(run, {10, 1, 11}), std::invalid_argument);
}

TEST(Experiments, BoldMoveLearnsFirstThenGoesBold) {
    const RunConfig run = run_config_for(find_experiment("bold-move"));
    const SeriesPlan plan = make_plan(run, {107, 1, std::nullopt});
    ASSERT_EQ(plan.phases.size(), 2u);
    EXPECT_EQ(plan.phases[0].assemblies, 100u);
    EXPECT_FALSE(plan.phases[0].learner.bold_move);
    EXPECT_TRUE(plan.phases[0].learner.flexible_range);  // Test3's data (§4.3.1)
    EXPECT_EQ(plan.phases[1].name, "bold");
    EXPECT_EQ(plan.phases[1].assemblies, 7u);  // Figure 4.5 shows 7
    EXPECT_TRUE(plan.phases[1].learner.bold_move);
    EXPECT_THROW(make_plan(run, {100, 1, std::nullopt}), std::invalid_argument);
}

}  // namespace
}  // namespace mitpar::series

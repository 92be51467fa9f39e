// The named experiments of chapter 4 and the phases they make.
#include "host_sim/series/experiments.hpp"

#include <gtest/gtest.h>

#include "firmware/learner/config_keys.hpp"
#include "host_sim/plant/presets.hpp"
#include "host_sim/plant/units.hpp"
#include "host_sim/series/make_plan.hpp"

namespace mitpar::series {
namespace {

TEST(Experiments, EveryIssueNameResolvesWithAValidConfig) {
    const std::vector<std::string> expected = {"basic",
                                               "flexible-range",
                                               "hysteresis",
                                               "force-states",
                                               "derivative-states",
                                               "compliant-wrist",
                                               "two-levels",
                                               "bold-move",
                                               "low-clearance",
                                               "low-clearance-compliant"};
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

// §4.4's remedy changes only the NAP step and the wrist's rotational stiffness: the steel
// peg, its clearance, the 0.002 in / 0.002 rad corrective moves and the rest stay those of
// the thesis' low-clearance series, so the two can be compared.
TEST(Experiments, LowClearanceCompliantIsLowClearanceWithAFinerNapStepOnASofterWrist) {
    const Experiment& thesis = find_experiment("low-clearance");
    const Experiment& remedy = find_experiment("low-clearance-compliant");
    EXPECT_DOUBLE_EQ(thesis.learner.increment_z, learner::LearnerConfig{}.increment_z);
    EXPECT_DOUBLE_EQ(remedy.learner.increment_z, 0.010);
    firmware::learner::Parameters a;
    firmware::learner::Parameters b;
    a.config = thesis.learner;
    b.config = remedy.learner;
    for (const firmware::learner::ConfigKey& key : firmware::learner::config_keys()) {
        if (std::string(key.name) != "increment_z") {
            EXPECT_EQ(key.get(a), key.get(b)) << key.name;
        }
    }
    EXPECT_EQ(remedy.baseline, thesis.baseline);

    const plant::PlantConfig stiff = plant::preset(thesis.plant_preset);
    const plant::PlantConfig soft = plant::preset(remedy.plant_preset);
    EXPECT_NEAR(soft.model.compliance.ktheta * plant::deg_to_rad(1.0), 25.0, 1e-9);
    EXPECT_LT(soft.model.compliance.ktheta, stiff.model.compliance.ktheta);
    plant::PlantConfig rest = soft;
    rest.name = stiff.name;
    rest.model.compliance.ktheta = stiff.model.compliance.ktheta;
    EXPECT_DOUBLE_EQ(rest.model.hole.width - rest.model.peg.width,
                     stiff.model.hole.width - stiff.model.peg.width);
    EXPECT_DOUBLE_EQ(rest.model.compliance.kx, stiff.model.compliance.kx);
    EXPECT_DOUBLE_EQ(rest.model.compliance.kz, stiff.model.compliance.kz);
    EXPECT_DOUBLE_EQ(rest.model.friction.mu_static, stiff.model.friction.mu_static);
    EXPECT_DOUBLE_EQ(rest.tilt_axis_depth, stiff.tilt_axis_depth);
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

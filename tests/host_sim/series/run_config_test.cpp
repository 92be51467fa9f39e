// Run-config files: the keys they take and the errors they give (file, line, key, range).
#include "host_sim/series/run_config.hpp"

#include <gtest/gtest.h>

#include "host_sim/plant/config_loader.hpp"

namespace mitpar::series {
namespace {

std::string error_of(const std::string& text) {
    try {
        load_run_config_string(text, "run.toml");
    } catch (const plant::ConfigError& e) {
        return e.what();
    }
    return "no error";
}

TEST(RunConfig, AppliesTheSectionsOverTheExperiment) {
    const RunConfig run = load_run_config_string(
        "experiment = \"hysteresis\"\n"
        "assemblies = 40\n"
        "seed = 5\n"
        "baseline = 3\n"
        "[learner]\n"
        "lower_force_limit = 0.75\n"
        "state_set = \"full7\"\n"
        "ranges.fx.levels = 8\n"
        "use_experience = true\n"
        "start_z = 1.5\n"
        "[plant]\n"
        "preset = \"steel_peg\"\n"
        "friction.mu_static = 0.4\n",
        "run.toml");
    EXPECT_EQ(run.experiment.name, "hysteresis");
    EXPECT_TRUE(run.experiment.learner.hysteresis);  // kept from the experiment
    EXPECT_DOUBLE_EQ(run.experiment.learner.lower_force_limit, 0.75);
    EXPECT_EQ(run.experiment.learner.state_set, learner::StateSet::kFull7);
    EXPECT_EQ(run.experiment.learner.ranges[0].levels, 8);
    EXPECT_DOUBLE_EQ(run.service.start_z, 1.5);
    EXPECT_EQ(run.plant.name, "steel_peg");
    EXPECT_DOUBLE_EQ(run.plant.model.friction.mu_static, 0.4);
    EXPECT_EQ(run.assemblies, 40u);
    EXPECT_EQ(run.seed, 5u);
    EXPECT_EQ(run.baseline, 3u);
    EXPECT_EQ(run.source, "config:run.toml");
}

TEST(RunConfig, PlantSectionWithoutPresetKeepsTheExperimentsPlant) {
    const RunConfig run = load_run_config_string(
        "experiment = \"compliant-wrist\"\n[plant]\nfriction.mu_static = 0.5\n", "run.toml");
    EXPECT_EQ(run.plant.name, "test7_wrist");
    EXPECT_DOUBLE_EQ(run.plant.model.compliance.kx, 5.0);
}

TEST(RunConfig, UnknownKeysNameLineAndKey) {
    EXPECT_EQ(error_of("assemblies = 3\nrepeats = 4\n"), "run.toml:2:11: unknown key 'repeats'");
    EXPECT_EQ(error_of("[learner]\n\nforce_limt = 2\n"),
              "run.toml:3:14: unknown key 'learner.force_limt'");
    EXPECT_EQ(error_of("[plant]\nfriction.mu = 0.2\n"), "run.toml:2:15: unknown key 'friction.mu'");
}

TEST(RunConfig, WrongTypes) {
    EXPECT_EQ(error_of("assemblies = \"many\"\n"),
              "run.toml:1:14: key 'assemblies': expected an integer in [1, 10000]");
    EXPECT_EQ(error_of("[learner]\nhysteresis = 1\n"),
              "run.toml:2:14: key 'learner.hysteresis': expected on or off (1/0, true/false, "
              "yes/no)");
    EXPECT_EQ(error_of("[learner]\nstate_set = \"nine\"\n"),
              "run.toml:2:13: key 'learner.state_set': expected one of default5 full7 test5 test6");
    EXPECT_EQ(error_of("[learner]\nranges.fx.levels = 6.5\n"),
              "run.toml:2:20: key 'learner.ranges.fx.levels': expected an integer in [2, 100]");
    EXPECT_EQ(error_of("learner = 3\n"),
              "run.toml:1:11: key 'learner': expected a table [learner]");
    EXPECT_EQ(error_of("experiment = 3\n"), "run.toml:1:14: key 'experiment': expected a string");
}

TEST(RunConfig, OutOfRangeValuesNameTheRange) {
    EXPECT_EQ(error_of("\nassemblies = 10001\n"),
              "run.toml:2:14: key 'assemblies': value 10001 out of range [1, 10000]");
    EXPECT_EQ(error_of("[learner]\nforce_limit = 500\n"),
              "run.toml:2:15: key 'learner.force_limit': value 500 out of range: expected a "
              "number in [0.01, 100]");
    EXPECT_EQ(error_of("[learner]\nranges.z.levels = 1\n"),
              "run.toml:2:19: key 'learner.ranges.z.levels': value 1 out of range: expected an "
              "integer in [2, 100]");
    const std::string plant = error_of("[plant]\n\n\nfriction.mu_static = 9\n");
    EXPECT_NE(plant.find("run.toml:4:"), std::string::npos) << plant;
    EXPECT_NE(plant.find("out of range [0, 2]"), std::string::npos) << plant;
}

TEST(RunConfig, OtherRejections) {
    EXPECT_NE(error_of("experiment = \"test11\"\n").find("known: basic, "), std::string::npos);
    EXPECT_NE(error_of("[learner]\nseed = 3\n").find("top-level 'seed'"), std::string::npos);
    EXPECT_NE(error_of("learning_before_bold = 10\n").find("only for experiment 'bold-move'"),
              std::string::npos);
    // Each key in range, the whole inconsistent: validate() names the field.
    EXPECT_NE(error_of("[learner]\nranges.fx.min = 3\nranges.fx.max = 1\n").find("[learner]"),
              std::string::npos);
    EXPECT_NE(error_of("assemblies = [1\n").find("run.toml:1:"), std::string::npos);
}

TEST(RunConfig, BoldMoveLearningLength) {
    const RunConfig run = load_run_config_string(
        "experiment = \"bold-move\"\nlearning_before_bold = 20\n", "run.toml");
    EXPECT_EQ(run.experiment.learning_before_bold, 20u);
}

TEST(RunConfig, KeyListCoversTheConsoleKeys) {
    const std::vector<std::string> keys = run_config_keys();
    const auto has = [&](const std::string& prefix) {
        for (const std::string& k : keys) {
            if (k.rfind(prefix, 0) == 0) {
                return true;
            }
        }
        return false;
    };
    EXPECT_TRUE(has("learner.ranges.dftheta_dz.levels "));
    EXPECT_TRUE(has("learner.bold_move "));
    EXPECT_TRUE(has("plant.friction.mu_static "));
    EXPECT_FALSE(has("learner.seed "));
}

}  // namespace
}  // namespace mitpar::series

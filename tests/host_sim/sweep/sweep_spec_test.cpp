// A sweep's axes from flags and a sweep file, and the errors naming the flag or the line.
#include "host_sim/sweep/sweep_spec.hpp"

#include <gtest/gtest.h>

#include "host_sim/plant/config_loader.hpp"
#include "host_sim/series/experiments.hpp"
#include "host_sim/sweep/sweep_error.hpp"

namespace mitpar::sweep {
namespace {

using Seeds = std::vector<std::uint64_t>;
using Names = std::vector<std::string>;

SweepFlags seeds(const std::string& list) {
    SweepFlags f;
    f.seeds = list;
    return f;
}

std::string error_of(const std::optional<SweepFile>& file, const SweepFlags& flags) {
    try {
        make_sweep_spec(file, flags);
    } catch (const std::exception& e) {  // SweepError, plant::ConfigError
        return e.what();
    }
    return "no error";
}

std::string file_error(const std::string& text) {
    return error_of(SweepFile{"sweep.toml", text}, {});
}

TEST(SweepSpec, FlagsAlone) {
    SweepFlags f = seeds("1-3");
    f.experiments = "basic, bold-move";
    f.assemblies = 40;
    f.vary = {"learner.force_limit=2.0,2.5", "learner.state_set=full7,test5"};
    const SweepSpec s = make_sweep_spec(std::nullopt, f);
    EXPECT_EQ(s.experiments, (Names{"basic", "bold-move"}));
    EXPECT_EQ(s.seeds, (Seeds{1, 2, 3}));
    EXPECT_EQ(s.assemblies, 40u);
    ASSERT_EQ(s.varied.size(), 2u);
    EXPECT_EQ(s.varied[0].key, "learner.force_limit");
    EXPECT_EQ(s.varied[0].shown, (Names{"2.0", "2.5"}));
    EXPECT_EQ(s.varied[0].toml, (Names{"2.0", "2.5"}));
    EXPECT_FALSE(s.varied[0].from_file);
    // Not TOML values: taken as strings.
    EXPECT_EQ(s.varied[1].toml, (Names{"\"full7\"", "\"test5\""}));
    EXPECT_EQ(s.varied[1].shown, (Names{"full7", "test5"}));
}

TEST(SweepSpec, EveryExperimentUnlessNamed) {
    EXPECT_EQ(make_sweep_spec(std::nullopt, seeds("1")).experiments, series::experiment_names());
}

TEST(SweepSpec, FileAxesAndFlagsOverThem) {
    const SweepFile file{"sweep.toml",
                         "experiments = [\"hysteresis\"]\n"
                         "seeds = [4, 5]\n"
                         "assemblies = 20\n"
                         "[vary]\n"
                         "learner.force_limit = [2.0, 3.0]\n"
                         "plant.friction.mu_static = [0.3]\n"};
    const SweepSpec s = make_sweep_spec(file, {});
    EXPECT_EQ(s.experiments, (Names{"hysteresis"}));
    EXPECT_EQ(s.seeds, (Seeds{4, 5}));
    EXPECT_FALSE(s.assemblies);  // the file's is a run-config key, read per series
    ASSERT_EQ(s.varied.size(), 2u);
    EXPECT_EQ(s.varied[0].key, "learner.force_limit");
    EXPECT_TRUE(s.varied[0].from_file);
    EXPECT_EQ(s.varied[1].key, "plant.friction.mu_static");
    EXPECT_EQ(s.varied[1].shown, (Names{"0.3"}));

    SweepFlags f = seeds("1-2");
    f.experiments = "basic";
    f.vary = {"learner.force_limit=4", "learner.increment_x=0.01,0.02"};
    const SweepSpec over = make_sweep_spec(file, f);
    EXPECT_EQ(over.experiments, (Names{"basic"}));
    EXPECT_EQ(over.seeds, (Seeds{1, 2}));
    ASSERT_EQ(over.varied.size(), 3u);
    EXPECT_EQ(over.varied[0].key, "learner.force_limit");  // replaced in its place
    EXPECT_EQ(over.varied[0].shown, (Names{"4"}));
    EXPECT_FALSE(over.varied[0].from_file);
    EXPECT_EQ(over.varied[2].key, "learner.increment_x");
}

TEST(SweepSpec, SeedsInAFileAsTextOrOneNumber) {
    EXPECT_EQ(make_sweep_spec(SweepFile{"s.toml", "seeds = \"2-4\"\n"}, {}).seeds,
              (Seeds{2, 3, 4}));
    EXPECT_EQ(make_sweep_spec(SweepFile{"s.toml", "seeds = 9\n"}, {}).seeds, (Seeds{9}));
}

TEST(SweepSpec, BadFlagsNameTheFlag) {
    SweepFlags f = seeds("1");
    f.experiments = "basic,test11";
    EXPECT_EQ(error_of(std::nullopt, f),
              "--experiments 'basic,test11': unknown experiment 'test11' (known: basic, "
              "flexible-range, hysteresis, force-states, derivative-states, compliant-wrist, "
              "two-levels, bold-move, low-clearance, low-clearance-compliant)");
    f.experiments = "basic,basic";
    EXPECT_EQ(error_of(std::nullopt, f),
              "--experiments 'basic,basic': experiment 'basic' given twice");
    f.experiments = "basic,";
    EXPECT_EQ(error_of(std::nullopt, f), "--experiments 'basic,': an empty experiment name");
    EXPECT_EQ(error_of(std::nullopt, {}), "no seeds: give --seeds LIST (such as 1-10)");
    EXPECT_EQ(error_of(std::nullopt, seeds("3-1")),
              "--seeds '3-1': '3-1' runs backwards: expected FIRST-LAST with FIRST <= LAST");

    const auto vary_error = [](const std::string& flag) {
        SweepFlags v = seeds("1");
        v.vary = {flag};
        return error_of(std::nullopt, v);
    };
    EXPECT_EQ(vary_error("learner.force_limit"),
              "--vary 'learner.force_limit': expected KEY=VALUE[,VALUE...]");
    EXPECT_EQ(vary_error("learner force=2"),
              "--vary 'learner force=2': 'learner force' is not a run-config key (dotted names, "
              "such as learner.force_limit)");
    EXPECT_EQ(vary_error("learner.force_limit=2,,3"),
              "--vary 'learner.force_limit=2,,3': an empty value");
    EXPECT_EQ(vary_error("learner.force_limit=2,2"),
              "--vary 'learner.force_limit=2,2': key 'learner.force_limit': value 2 given twice");
    EXPECT_EQ(vary_error("seed=1,2"),
              "--vary 'seed=1,2': key 'seed': a sweep names its seeds in 'seeds' (or --seeds)");
    SweepFlags both = seeds("1");
    both.assemblies = 40;
    both.vary = {"assemblies=40,60"};
    EXPECT_EQ(error_of(std::nullopt, both),
              "key 'assemblies' is varied and --assemblies gives every series one value: give "
              "one or the other");
    EXPECT_EQ(vary_error("experiment=basic"),
              "--vary 'experiment=basic': key 'experiment': a sweep names its experiments in "
              "'experiments' (or --experiments)");
}

TEST(SweepSpec, BadFilesNameLineAndKey) {
    EXPECT_EQ(file_error("seeds = 1\nexperiment = \"basic\"\n"),
              "sweep.toml:2:14: key 'experiment': a sweep names its experiments in "
              "'experiments' (or --experiments)");
    EXPECT_EQ(file_error("seeds = 1\nexperiments = [\"basic\", 3]\n"),
              "sweep.toml:2:15: key 'experiments': expected a list of names, such as "
              "[\"basic\", \"bold-move\"]");
    EXPECT_EQ(file_error("seeds = 1\nexperiments = [\"basik\"]\n"),
              "sweep.toml:2:15: key 'experiments': unknown experiment 'basik' (known: basic, "
              "flexible-range, hysteresis, force-states, derivative-states, compliant-wrist, "
              "two-levels, bold-move, low-clearance, low-clearance-compliant)");
    EXPECT_EQ(file_error("seeds = \"1-\"\n"),
              "sweep.toml:1:9: key 'seeds' '1-': '' is not a seed (an integer in [0, "
              "9007199254740992])");
    EXPECT_EQ(file_error("seeds = [1, 2.5]\n"), "sweep.toml:1:13: key 'seeds': expected integers");
    EXPECT_EQ(file_error("seeds = true\n"),
              "sweep.toml:1:9: key 'seeds': expected a list such as \"1-10\", [1, 2, 3] or 7");
    EXPECT_EQ(file_error("seeds = 1\nvary = 2\n"),
              "sweep.toml:2:8: key 'vary': expected a table [vary]");
    EXPECT_EQ(file_error("seeds = 1\n[vary]\nlearner.force_limit = 2.5\n"),
              "sweep.toml:3:23: key 'vary.learner.force_limit': expected a list of values, such "
              "as [2.0, 2.5]");
    EXPECT_EQ(file_error("seeds = 1\n[vary]\nlearner.force_limit = []\n"),
              "sweep.toml:3:23: key 'vary.learner.force_limit': expected a list of values, such "
              "as [2.0, 2.5]");
    EXPECT_EQ(file_error("seeds = 1\n[vary]\nseed = [1, 2]\n"),
              "sweep.toml:3:8: key 'seed': a sweep names its seeds in 'seeds' (or --seeds)");
    EXPECT_EQ(file_error("seeds = 1\n[vary]\nlearner.force_limit = [2.5, 2.5]\n"),
              "sweep.toml:3:23: key 'learner.force_limit': value 2.5 given twice");
    EXPECT_EQ(file_error("seeds = [\n"),
              "sweep.toml:1:11: Error while parsing array: encountered end-of-file");
    EXPECT_EQ(file_error("assemblies = 3\n"),
              "no seeds: give --seeds LIST (such as 1-10) or 'seeds' in sweep.toml");
}

// Found by tests/fuzz/host_sim/sweep/sweep_spec_fuzz.cpp: a [vary] key with a quoted part
// holding a '.' was taken, and making the grid looked it up part by part and followed a
// null node.
TEST(SweepSpec, AVariedKeyWithAQuotedDottedPartIsRefused) {
    EXPECT_EQ(file_error("experiments = [\"basic\"]\nseeds = \"0-3\"\n[vary]\n"
                         "learner.'ranges.z.levels' = [4]\n"),
              "sweep.toml:4:29: key 'vary.learner.ranges.z.levels': the quoted part "
              "'ranges.z.levels' holds a '.'; write each part of the key unquoted, such as "
              "learner.ranges.z.levels");
    EXPECT_EQ(file_error("experiments = [\"basic\"]\nseeds = 1\n[vary]\n'learner.x' = [1]\n"),
              "sweep.toml:4:15: key 'vary.learner.x': the quoted part 'learner.x' holds a '.'; "
              "write each part of the key unquoted, such as learner.ranges.z.levels");
}

TEST(SweepSpec, UnreadableFile) {
    try {
        read_sweep_file("/nonexistent/sweep.toml");
        FAIL() << "no error";
    } catch (const SweepError& e) {
        EXPECT_STREQ(e.what(), "/nonexistent/sweep.toml: cannot read the sweep file");
    }
}

}  // namespace
}  // namespace mitpar::sweep

// `mitpar-sim sweep` and `merge` end to end with a scripted runner standing in for the cell:
// a sweep's series hold the bytes `run` writes for the same series, sharded and --jobs
// sweeps merge to the same sweep.csv, and bad input is refused with exit 2 naming it.
#include "host_sim/cli/sweep_command.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "host_sim/cli/merge_command.hpp"
#include "host_sim/cli/run_command.hpp"
#include "host_sim/sweep/text_file.hpp"
#include "tests/host_sim/cli/scripted_runner.hpp"
#include "tests/host_sim/sweep/fake_environment.hpp"
#include "tests/host_sim/sweep/hand_made_sweep.hpp"

namespace mitpar::sim {
namespace {

namespace fs = std::filesystem;

using sweep::testing::environment;
using sweep::testing::fresh_dir;

std::string file_text(const fs::path& path) {
    return sweep::read_text_file(path).value_or("(cannot read " + path.string() + ")");
}

// summary.json without its two wall-clock lines (host_sim/series/series_summary.hpp).
std::string summary_without_timing(const fs::path& path) {
    std::istringstream in(file_text(path));
    std::string kept, line;
    while (std::getline(in, line)) {
        if (line.find("\"wall_seconds\"") == std::string::npos &&
            line.find("\"speedup\"") == std::string::npos) {
            kept += line + "\n";
        }
    }
    return kept;
}

SweepOptions small_sweep(const fs::path& out) {
    SweepOptions o;
    o.flags.experiments = "hysteresis,basic";
    o.flags.seeds = "1-3";
    o.flags.assemblies = 3;
    o.flags.baseline = 0;
    o.out = out.string();
    o.plots = false;
    return o;
}

int sweep(const SweepOptions& o, std::string* err_text = nullptr,
          const sweep::Environment& env = environment()) {
    std::ostringstream progress, err;
    const int status = execute_sweep(o, testing::scripted(), env, progress, err);
    if (err_text != nullptr) {
        *err_text = err.str();
    }
    return status;
}

TEST(SweepCommand, EachSeriesHoldsWhatRunWritesForIt) {
    const fs::path dir = fresh_dir("cli_as_run");
    SweepOptions o = small_sweep(dir / "sweep");
    o.jobs = 2;
    ASSERT_EQ(sweep(o), 0);
    for (const char* folder : {"hysteresis_seed1", "hysteresis_seed2", "hysteresis_seed3",
                               "basic_seed1", "basic_seed2", "basic_seed3"}) {
        EXPECT_TRUE(fs::exists(dir / "sweep" / folder / "complete.json")) << folder;
    }
    RunOptions run;
    run.experiment = "hysteresis";
    run.assemblies = 3;
    run.seed = 2;
    run.baseline = 0;
    run.out = (dir / "run").string();
    run.plots = false;
    std::ostringstream out, err;
    ASSERT_EQ(execute_run(run, testing::scripted(), out, err, false), 0) << err.str();
    for (const char* file : {"assemblies.csv", "branch_points.csv", "table.txt"}) {
        EXPECT_EQ(file_text(dir / "sweep" / "hysteresis_seed2" / file),
                  file_text(dir / "run" / file))
            << file;
    }
    EXPECT_EQ(summary_without_timing(dir / "sweep" / "hysteresis_seed2" / "summary.json"),
              summary_without_timing(dir / "run" / "summary.json"));
    fs::remove_all(dir);
}

TEST(SweepCommand, ShardedAndParallelSweepsMergeToTheSameCsv) {
    const fs::path dir = fresh_dir("cli_shards");
    ASSERT_EQ(sweep(small_sweep(dir / "alone")), 0);
    SweepOptions o = small_sweep(dir / "sharded");
    for (const char* shard : {"2/4", "4/4", "1/4"}) {
        o.shard = shard;
        ASSERT_EQ(sweep(o), 0) << shard;
    }
    // The last shard from a Slurm array task's environment, two series at a time.
    o.shard.clear();
    o.jobs = 2;
    ASSERT_EQ(sweep(o, nullptr,
                    environment({{"SLURM_ARRAY_TASK_ID", "2"},
                                 {"SLURM_ARRAY_TASK_MIN", "0"},
                                 {"SLURM_ARRAY_TASK_COUNT", "4"}})),
              0);
    std::ostringstream out, err;
    ASSERT_EQ(execute_merge((dir / "alone").string(), false, out, err), 0) << err.str();
    ASSERT_EQ(execute_merge((dir / "sharded").string(), false, out, err), 0) << err.str();
    const std::string csv = file_text(dir / "alone" / "sweep.csv");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);  // the header and 6 series
    EXPECT_EQ(file_text(dir / "sharded" / "sweep.csv"), csv);
    EXPECT_EQ(file_text(dir / "sharded" / "sweep.md"), file_text(dir / "alone" / "sweep.md"));
    fs::remove_all(dir);
}

TEST(SweepCommand, BadInputIsExit2NamingIt) {
    const fs::path dir = fresh_dir("cli_bad") / "out";
    std::string err;
    SweepOptions o = small_sweep(dir);
    o.flags.seeds = "1-";
    EXPECT_EQ(sweep(o, &err), 2);
    EXPECT_EQ(err,
              "mitpar-sim sweep: --seeds '1-': '' is not a seed (an integer in [0, "
              "9007199254740992])\n");
    o = small_sweep(dir);
    o.shard = "0/3";
    EXPECT_EQ(sweep(o, &err), 2);
    EXPECT_EQ(err, "mitpar-sim sweep: --shard '0/3': K must be in 1..3\n");
    o = small_sweep(dir);
    o.flags.vary = {"learner.force_limt=2"};
    EXPECT_EQ(sweep(o, &err), 2);
    EXPECT_EQ(err,
              "mitpar-sim sweep: --vary learner.force_limt=2: unknown key "
              "'learner.force_limt'\n");
    o = small_sweep(dir);
    EXPECT_EQ(sweep(o, &err, environment({{"SLURM_ARRAY_TASK_ID", "3"}})), 2);
    EXPECT_EQ(err,
              "mitpar-sim sweep: SLURM_ARRAY_TASK_ID is set (3) but SLURM_ARRAY_TASK_COUNT "
              "is not; give the shard with --shard K/N\n");
    o.config_file = (dir / "missing.toml").string();
    EXPECT_EQ(sweep(o, &err), 2);
    EXPECT_NE(err.find("missing.toml: cannot read the sweep file"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir));  // nothing was run
    fs::remove_all(dir.parent_path());

    std::ostringstream progress, err_stream;
    EXPECT_EQ(execute_sweep(small_sweep(dir), nullptr, environment(), progress, err_stream), 2);
    EXPECT_NE(err_stream.str().find("no SeriesRunner for the cell was given"), std::string::npos);
}

TEST(SweepCommand, ParsedFromTheCommandLine) {
    const fs::path dir = fresh_dir("cli_parsed");
    CLI::App app;
    int status = -1;
    add_sweep_command(app, testing::scripted(), status);
    std::vector<std::string> args{"sweep",
                                  "--experiments",
                                  "basic",
                                  "--seeds",
                                  "4",
                                  "--assemblies",
                                  "3",
                                  "--baseline",
                                  "0",
                                  "--vary",
                                  "learner.force_limit=2.0,2.5",
                                  "--no-plots",
                                  "--out",
                                  dir.string()};
    std::reverse(args.begin(), args.end());
    app.parse(args);
    EXPECT_EQ(status, 0);
    EXPECT_TRUE(fs::exists(dir / "basic+learner.force_limit=2.0_seed4" / "complete.json"));
    EXPECT_TRUE(fs::exists(dir / "basic+learner.force_limit=2.5_seed4" / "complete.json"));
    fs::remove_all(dir);
}

TEST(MergeCommand, NamesWhatItLeftOut) {
    const fs::path dir = fresh_dir("cli_merge");
    std::ostringstream out, err;
    EXPECT_EQ(execute_merge(dir.string(), false, out, err), 2);
    EXPECT_NE(err.str().find(": no finished series (no folder with complete.json)"),
              std::string::npos)
        << err.str();
    ASSERT_EQ(sweep(small_sweep(dir)), 0);
    fs::remove(dir / "basic_seed2" / "complete.json");  // as if killed before the end
    err.str("");
    EXPECT_EQ(execute_merge(dir.string(), false, out, err), 1);
    EXPECT_EQ(err.str(),
              "mitpar-sim merge: 1 folder(s) hold no finished series, left out: basic_seed2\n");
    const std::string csv = file_text(dir / "sweep.csv");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);  // the header and 5 series
    fs::remove_all(dir);
}

}  // namespace
}  // namespace mitpar::sim

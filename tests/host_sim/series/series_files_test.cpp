// The output folder written while a series runs (SeriesFiles) holds the same bytes as the
// one written whole from a log that kept everything, consoles arriving in pieces included.
#include "host_sim/series/series_files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "host_sim/series/series_outputs.hpp"
#include "tests/host_sim/series/synthetic_series.hpp"

namespace mitpar::series {
namespace {

using namespace testing;
namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
    const fs::path dir = fs::path(::testing::TempDir()) /
                         ("series_files_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    return dir;
}

std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

SeriesOutcome outcome_with_consoles(const std::string& learner_rest) {
    SeriesOutcome o;
    o.completed = true;
    o.sim_time_us = 800'000'000;
    o.consoles = {{"servo", "servo> "}, {"learner", learner_rest}};
    return o;
}

TEST(SeriesFiles, WriteWhatTheWholeFileWritersWrite) {
    const SummaryContext context{"basic", 7, true, {}};
    const fs::path whole = fresh_dir("whole");
    SeriesLog log;
    feed_eighty(log);
    SeriesOutcome all = outcome_with_consoles("learner> status\nstate: idle\nlearner> ");
    write_series_outputs(whole, log, all, context, 0.0);

    const fs::path streamed = fresh_dir("streamed");
    {
        SeriesFiles files(streamed, false);
        feed_eighty(files);
        files.on_console("learner", "learner> status\n");
        files.on_console("learner", "state: idle\n");
        files.finish(outcome_with_consoles("learner> "), context, 0.0);
    }
    for (const char* name : {"assemblies.csv", "branch_points.csv", "table.txt", "summary.json",
                             "consoles/servo.log", "consoles/learner.log"}) {
        EXPECT_EQ(slurp(streamed / name), slurp(whole / name)) << name;
    }
    EXPECT_FALSE(fs::exists(streamed / "operator.log"));  // nobody freed a peg
    EXPECT_FALSE(fs::exists(streamed / "learning_curve.dat"));
}

TEST(SeriesFiles, OperatorLinesGoToTheirOwnFile) {
    const fs::path dir = fresh_dir("operator");
    SeriesFiles files(dir, true);
    files.on_operator("after assembly 3 the peg was freed by hand");
    files.finish(SeriesOutcome{}, {"basic", 1, true, {}}, 0.0);
    EXPECT_EQ(slurp(dir / "operator.log"), "after assembly 3 the peg was freed by hand\n");
    EXPECT_TRUE(fs::exists(dir / "learning_curve.dat"));
}

TEST(SeriesFiles, DiscardLeavesNothing) {
    const fs::path dir = fresh_dir("discard");
    SeriesFiles files(dir, true);
    files.on_console("servo", "servo> ");
    files.discard();
    EXPECT_FALSE(fs::exists(dir));
}

TEST(SeriesFiles, AFolderThatCannotBeMadeIsNamed) {
    const fs::path file = fresh_dir("blocker");
    std::ofstream(file) << "a file, not a folder";
    try {
        SeriesFiles files(file / "out", false);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find((file / "out").string()), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace mitpar::series

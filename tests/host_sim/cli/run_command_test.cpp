// `mitpar-sim run` option validation, the not-built-in refusal, and the whole path from a
// runner's messages to the output files (with a scripted runner standing in for the cell).
#include "host_sim/cli/run_command.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "host_sim/cli/table_command.hpp"
#include "host_sim/series/progress.hpp"
#include "host_sim/series/series_log.hpp"
#include "tests/host_sim/cli/scripted_runner.hpp"

namespace mitpar::sim {
namespace {

namespace fs = std::filesystem;

struct Parsed {
    int exit_code = -1;
    std::string error;
};

Parsed parse(std::vector<std::string> args, RunnerFactory factory = nullptr) {
    CLI::App app;
    Parsed p;
    add_run_command(app, std::move(factory), p.exit_code);
    std::reverse(args.begin(), args.end());
    try {
        app.parse(args);
    } catch (const CLI::ParseError& e) {
        p.error = e.what();
    }
    return p;
}

TEST(RunOptions, AssembliesMustBeInRange) {
    EXPECT_NE(parse({"run", "--experiment", "basic", "--assemblies", "0"}).error, "");
    EXPECT_NE(parse({"run", "--experiment", "basic", "--assemblies", "10001"}).error, "");
    EXPECT_NE(parse({"run", "--experiment", "basic", "--assemblies", "many"}).error, "");
    EXPECT_NE(parse({"run", "--experiment", "basic", "--baseline", "-1"}).error, "");
}

TEST(RunOptions, ExperimentAndConfigExcludeEachOther) {
    const std::string file =
        fs::temp_directory_path() / ("mitpar_run_options_" + std::to_string(::getpid()) + ".toml");
    std::ofstream(file) << "assemblies = 3\n";
    EXPECT_NE(parse({"run", "--experiment", "basic", "--config", file}).error, "");
    EXPECT_NE(parse({"run", "--config", "/nonexistent/run.toml"}).error, "");
    fs::remove(file);
}

TEST(RunOptions, WithoutARunnerItRefusesWithExit2) {
    const Parsed p = parse({"run", "--experiment", "basic"});
    EXPECT_EQ(p.error, "");
    EXPECT_EQ(p.exit_code, 2);
    std::ostringstream out, err;
    RunOptions o;
    o.experiment = "basic";
    EXPECT_EQ(execute_run(o, nullptr, out, err, false), 2);
    EXPECT_NE(err.str().find("no SeriesRunner"), std::string::npos);
}

TEST(RunOptions, AnUnknownEngineOrAMissingImageIsExit2WithTheReason) {
    EXPECT_NE(parse({"run", "--experiment", "basic", "--engine", "qemu"}).error, "");
    std::ostringstream out, err;
    RunOptions o;
    o.experiment = "basic";
    o.engine = {"emulated", "/nonexistent/images"};
    EXPECT_EQ(execute_run(o, nullptr, out, err, false), 2);
    EXPECT_NE(err.str().find("--images /nonexistent/images: no servo.srec"), std::string::npos)
        << err.str();
}

TEST(RunOptions, BadChoicesAreExit2WithTheReason) {
    std::ostringstream out, err;
    RunOptions o;
    EXPECT_EQ(execute_run(o, nullptr, out, err, false), 2);  // neither
    EXPECT_NE(err.str().find("exactly one of --experiment"), std::string::npos);
    o.experiment = "test11";
    EXPECT_EQ(execute_run(o, nullptr, out, err, false), 2);
    EXPECT_NE(err.str().find("known: basic, flexible-range"), std::string::npos);
    o.experiment = "bold-move";
    o.assemblies = 60;
    EXPECT_EQ(execute_run(o, nullptr, out, err, false), 2);
    EXPECT_NE(err.str().find("100 learning assemblies"), std::string::npos);
}

TEST(RunCommand, ScriptedSeriesWritesEveryFile) {
    const fs::path dir = fs::temp_directory_path() / ("mitpar_run_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    series::SeriesPlan seen;
    const Parsed p = parse({"run", "--experiment", "hysteresis", "--assemblies", "3", "--seed",
                            "42", "--out", dir.string(), "--no-plots"},
                           testing::scripted(&seen));
    EXPECT_EQ(p.error, "");
    EXPECT_EQ(p.exit_code, 0);
    EXPECT_EQ(seen.total_assemblies(), 3u);
    EXPECT_EQ(seen.seed, 42u);
    EXPECT_TRUE(seen.phases.at(0).learner.hysteresis);
    for (const char* f : {"assemblies.csv", "branch_points.csv", "table.txt", "summary.json"}) {
        EXPECT_TRUE(fs::exists(dir / f)) << f;
    }
    std::ifstream csv(dir / "branch_points.csv");
    std::string header, first;
    std::getline(csv, header);
    std::getline(csv, first);
    EXPECT_EQ(first, "1,inserted,1,1 0 0 0 0,2,0");
    fs::remove_all(dir);
}

TEST(RunCommand, ProgressLinesEveryTenOffATerminal) {
    series::SeriesLog log;
    std::ostringstream err;
    series::ProgressObserver progress(log, 25, err, false);
    for (std::uint32_t n = 1; n <= 25; ++n) {
        protocol::AssemblyRecord r;
        r.number = n;
        r.necessary_x_moves = r.total_x_moves = r.branch_points = 1;
        progress.on_assembly(r, n * 2'000'000);
    }
    progress.finish();
    EXPECT_EQ(err.str(),
              "assembly 10/25  inserted 10  PI1 --  sim 20.0 s\n"
              "assembly 20/25  inserted 20  PI1 1.00  sim 40.0 s\n"
              "assembly 25/25  inserted 25  PI1 1.00  sim 50.0 s\n");
    EXPECT_EQ(log.finished(), 25u);
}

TEST(TableCommand, ExportImportRoundTripAndLineNumbers) {
    const fs::path dir = fs::temp_directory_path() / ("mitpar_table_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string text =
        "3 2 5 0 5 -8 -9 -8 -12 0 0 0 0 0 0 4\n2 4 0 5 2 9 10 8 14 4 6 8 6 5 4 101\n";
    std::ofstream(dir / "in.txt") << text;
    std::ostringstream err;
    ASSERT_EQ(table_import((dir / "in.txt").string(), (dir / "t.bin").string(), err), 0)
        << err.str();
    ASSERT_EQ(table_export((dir / "t.bin").string(), (dir / "out.txt").string(), err), 0)
        << err.str();
    std::ifstream back(dir / "out.txt");
    std::stringstream s;
    s << back.rdbuf();
    EXPECT_EQ(s.str(), text);

    std::ofstream(dir / "bad.txt") << text << "1 2 x 4 5 1 1 1 1 1 1 1 1 1 1 3\n";
    EXPECT_EQ(table_import((dir / "bad.txt").string(), (dir / "b.bin").string(), err), 1);
    EXPECT_NE(err.str().find("bad.txt:3: "), std::string::npos) << err.str();
    EXPECT_EQ(table_export((dir / "in.txt").string(), (dir / "x.txt").string(), err), 1);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace mitpar::sim

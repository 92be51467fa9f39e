// The exact bytes of assemblies.csv, branch_points.csv, table.txt and summary.json for a
// small series, and that the same input gives the same files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "host_sim/series/csv_writers.hpp"
#include "host_sim/series/series_outputs.hpp"
#include "host_sim/series/summary_json.hpp"
#include "tests/host_sim/series/synthetic_series.hpp"

namespace mitpar::series {
namespace {

using namespace testing;
namespace fs = std::filesystem;

// 1 inserted (duration measured from kStarted: 1.5 s), 2 failed on the move limit
// (duration in the record), 3 a zero-move insertion.
SeriesLog small_series() {
    SeriesLog log;
    log.on_assembly(started(1), 0);
    log.on_assembly(finished(1, 5, 7, 2, 2), 1'500'000);
    log.on_branch_point(branch(1, 0, {3, 2, 5, 0, 2}, -5, 2));
    log.on_branch_point(branch(1, 1, {3, 1, 5, 0, 3}, 0, -1));
    log.on_assembly(started(2), 1'600'000);
    log.on_assembly(
        finished(2, 3, 9, 1, 1, AssemblyOutcome::kFailed, AssemblyReason::kMoveLimit, 2'000'000),
        3'600'000);
    log.on_branch_point(branch(2, 0, {1, -1, 4}, 9, 0));
    log.on_assembly(started(3), 3'700'000);
    log.on_assembly(finished(3, 0, 0, 0, 0), 4'000'000);
    return log;
}

SeriesOutcome small_outcome() {
    SeriesOutcome o;
    o.completed = true;
    o.sim_time_us = 4'000'000;
    learner::StateEntry e;
    e.key.count = 5;
    e.key.index = {3, 2, 5, 0, 2};
    e.distance = {-5, -4, 0, 0, 0, 0, 0, 0, 0, 0};
    e.visits = 2;
    o.table.push_back(e);
    e.key.index = {3, 1, 5, 0, 3};
    e.distance = {-3, -2, -4, -1, -2, -3, -2, -5, -3, -4};
    e.visits = 13;  // the ring has wrapped: slots as stored, written as they are
    o.table.push_back(e);
    return o;
}

TEST(Writers, AssembliesCsv) {
    std::ostringstream out;
    write_assemblies_csv(small_series(), out);
    EXPECT_EQ(out.str(),
              "number,outcome,reason,necessary_x_moves,total_x_moves,new_states,states_visited,"
              "branch_points,sim_seconds,pi1,pi2\n"
              "1,inserted,none,5,7,2,2,2,1.500000,,\n"
              "2,failed,move limit,3,9,1,1,1,2.000000,,\n"
              "3,inserted,none,0,0,0,0,0,0.300000,,\n");
}

TEST(Writers, AssembliesCsvCarriesTheWindows) {
    SeriesLog log;
    for (std::uint32_t n = 1; n <= 21; ++n) {
        log.on_assembly(finished(n, 1, n == 1 ? 4 : 1, n == 1 ? 1 : 0, 1,
                                 AssemblyOutcome::kInserted, AssemblyReason::kNone, 1'000'000),
                        0);
    }
    std::ostringstream out;
    write_assemblies_csv(log, out);
    std::istringstream in(out.str());
    std::string header, first, second, third;
    std::getline(in, header);
    std::getline(in, first);
    std::getline(in, second);
    std::getline(in, third);
    // Window 1..20: 20 of 23 moves, 1 of 20 states new; window 2..21: 20 of 20, 0 new.
    EXPECT_EQ(first, "1,inserted,none,1,4,1,1,1,1.000000,0.869565,0.050000");
    EXPECT_EQ(second, "2,inserted,none,1,1,0,1,1,1.000000,1.000000,0.000000");
    EXPECT_EQ(third, "3,inserted,none,1,1,0,1,1,1.000000,,");
}

TEST(Writers, BranchPointsCsv) {
    std::ostringstream out;
    write_branch_points_csv(small_series(), out);
    EXPECT_EQ(out.str(),
              "assembly,outcome,branch,states,net_x,net_theta\n"
              "1,inserted,1,3 2 5 0 2,-5,2\n"
              "1,inserted,2,3 1 5 0 3,0,-1\n"
              "2,failed,1,1 -1 4,9,0\n");
}

TEST(Writers, SummaryJson) {
    SeriesSummary s = summarize(small_series(), 4'000'000, 0.5);
    // Assembly 1 the baseline: learning 2 and 3, no window; one state, visited once in two
    // assemblies.
    s.learning = learning_axes(small_series().rows(), small_series().branch_points(), 1);
    std::ostringstream out;
    write_summary_json(s, {"basic", 7, true, ""}, out);
    EXPECT_EQ(out.str(),
              "{\n"
              "  \"experiment\": \"basic\",\n"
              "  \"seed\": 7,\n"
              "  \"completed\": true,\n"
              "  \"error\": null,\n"
              "  \"assemblies\": 3,\n"
              "  \"success_rate\": 0.666667,\n"
              "  \"success_rate_after_50\": null,\n"
              "  \"converged_at\": null,\n"
              "  \"learning_assemblies_to_pi1_0_8\": null,\n"
              "  \"learning_assemblies_to_pi1_0_9\": null,\n"
              "  \"coverage_visits_90\": 1,\n"
              "  \"visits_per_assembly\": 0.5,\n"
              "  \"pi1_after_50\": null,\n"
              "  \"distinct_states\": 3,\n"
              "  \"state_visits\": 3,\n"
              "  \"states_first_seen_in_first_20\": 1.0,\n"
              "  \"median_branch_points_last_50\": 1.0,\n"
              "  \"sim_seconds\": 4.0,\n"
              "  \"wall_seconds\": 0.5,\n"
              "  \"speedup\": 8.0\n"
              "}\n");
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

fs::path fresh_dir(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("mitpar_writers_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    return dir;
}

TEST(Writers, TableTxtIsFigure25) {
    const fs::path dir = fresh_dir("table");
    write_series_outputs(dir, small_series(), small_outcome(), {"basic", 1, true, ""}, 0.0);
    EXPECT_EQ(slurp(dir / "table.txt"),
              "3 2 5 0 2 -5 -4 0 0 0 0 0 0 0 0 2\n"
              "3 1 5 0 3 -3 -2 -4 -1 -2 -3 -2 -5 -3 -4 13\n");
    fs::remove_all(dir);
}

// A log that keeps everything keeps what the runner handed on of each console while the
// series ran: the console file has it, then the outcome's rest, nothing lost.
TEST(Writers, ConsoleLogsHaveWhatWasHandedOnThenTheRest) {
    const fs::path dir = fresh_dir("consoles");
    SeriesLog log = small_series();
    log.on_console("learner", "MITPAR learner image\n");
    log.on_console("learner", "learner> ");
    SeriesOutcome outcome = small_outcome();
    outcome.consoles = {{"servo", "servo> "}, {"learner", "status\n"}};
    write_series_outputs(dir, log, outcome, {"basic", 1, true, ""}, 0.0);
    EXPECT_EQ(slurp(dir / "consoles" / "learner.log"), "MITPAR learner image\nlearner> status\n");
    EXPECT_EQ(slurp(dir / "consoles" / "servo.log"), "servo> ");
    fs::remove_all(dir);
}

TEST(Writers, SummaryJsonTakesTheLearningFiguresFromTheContextsBaseline) {
    const fs::path dir = fresh_dir("baseline");
    write_series_outputs(dir, small_series(), small_outcome(), {"basic", 1, true, "", 1}, 0.0);
    const std::string json = slurp(dir / "summary.json");
    EXPECT_NE(json.find("\"coverage_visits_90\": 1,"), std::string::npos) << json;
    EXPECT_NE(json.find("\"visits_per_assembly\": 0.5,"), std::string::npos) << json;
    fs::remove_all(dir);
}

TEST(Writers, SameInputSameBytes) {
    const fs::path a = fresh_dir("a");
    const fs::path b = fresh_dir("b");
    SeriesLog log_a;
    SeriesLog log_b;
    feed_eighty(log_a);
    feed_eighty(log_b);
    write_series_outputs(a, log_a, small_outcome(), {"basic", 3, true, ""}, 1.25);
    write_series_outputs(b, log_b, small_outcome(), {"basic", 3, true, ""}, 1.25);
    for (const char* f : {"assemblies.csv", "branch_points.csv", "table.txt", "summary.json"}) {
        const std::string bytes = slurp(a / f);
        EXPECT_FALSE(bytes.empty()) << f;
        EXPECT_EQ(bytes, slurp(b / f)) << f;
    }
    // Existing files are overwritten, not appended to.
    write_series_outputs(a, log_a, small_outcome(), {"basic", 3, true, ""}, 1.25);
    EXPECT_EQ(slurp(a / "assemblies.csv"), slurp(b / "assemblies.csv"));
    fs::remove_all(a);
    fs::remove_all(b);
}

}  // namespace
}  // namespace mitpar::series

// Series on the whole cell: the output files are a function of the seed alone; a peg
// wedged in its hole is freed by the operator and the series goes on, unless it wedges
// every time; a board that stops answering ends the series.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "host_sim/cell/native_engine.hpp"
#include "tests/host_sim/cell/series_run.hpp"

namespace mitpar::cell {
namespace {

using series_run::basic_plan;
using series_run::kFiles;
using series_run::run_to;
using series_run::SeriesRun;
using series_run::slurp;

TEST(CellSeries, SameSeedSameFilesOtherSeedOtherFiles) {
    // Three assemblies, one of them a no-learning baseline: both phases, both part changes.
    const SeriesRun a = run_to(basic_plan(3, 11, 1), "a");
    const SeriesRun b = run_to(basic_plan(3, 11, 1), "b");
    const SeriesRun c = run_to(basic_plan(3, 12, 1), "c");
    ASSERT_TRUE(a.outcome.completed) << a.outcome.error;
    ASSERT_TRUE(c.outcome.completed) << c.outcome.error;
    for (const char* file : kFiles) {
        EXPECT_EQ(slurp(a.dir / file), slurp(b.dir / file)) << file;
    }
    EXPECT_NE(slurp(a.dir / "assemblies.csv"), slurp(c.dir / "assemblies.csv"));
}

// The native engine with a fault scheduled before the series starts.
template <typename Schedule>
EngineFactory with_fault(Schedule schedule) {
    const EngineFactory native = native_engine(series_scheduler());
    return [native, schedule](const plant::PlantConfig& plant, std::uint64_t seed) {
        std::unique_ptr<CellEngine> built = native(plant, seed);
        schedule(built->faults());
        return built;
    };
}

// A log that also keeps what the operator said and what the learner printed.
struct OperatorWatch final : series::SeriesLog {
    void on_operator(const std::string& line) override { lines.push_back(line); }
    void on_console(const std::string& board, std::string_view text) override {
        if (board == "learner") {
            learner.append(text);
        }
    }
    std::vector<std::string> lines;
    std::string learner;
};

struct Watched {
    series::SeriesOutcome outcome;
    std::vector<series::AssemblyRow> rows;
    std::vector<std::string> operator_lines;
    std::string learner_console;  // all of it
};

Watched run_watched(std::uint32_t assemblies, const EngineFactory& engine) {
    CellSeriesRunner runner(CellRunnerOptions{engine});
    OperatorWatch watch;
    Watched w;
    w.outcome = runner.run(basic_plan(assemblies, 5, 0), watch);  // no baseline phase
    w.rows = watch.rows();
    w.operator_lines = watch.lines;
    w.learner_console = watch.learner + w.outcome.consoles.back().text;
    return w;
}

// 40 s of simulated time is inside the series's first or second assembly.
constexpr engine::SimTime kJamAt = 40 * engine::kSecond;

TEST(CellSeries, AWedgedPegIsFreedByHandAndTheSeriesGoesOn) {
    const Watched w =
        run_watched(4, with_fault([](engine::FaultInjector& f) { f.jam_peg(kJamAt, 1); }));
    ASSERT_TRUE(w.outcome.completed) << w.outcome.error;
    EXPECT_EQ(w.outcome.pegs_freed, 1u);
    ASSERT_EQ(w.operator_lines.size(), 1u);
    EXPECT_NE(w.operator_lines[0].find("freed by hand"), std::string::npos) << w.operator_lines[0];
    // Every planned assembly has its row, numbered on across the restart; the wedged one
    // failed (aborted on the overload), the ones after it were assembled again.
    ASSERT_EQ(w.rows.size(), 4u);
    std::size_t overloaded = 0;
    for (std::size_t i = 0; i < w.rows.size(); ++i) {
        EXPECT_EQ(w.rows[i].record.number, i + 1);
        overloaded += w.rows[i].record.reason == protocol::AssemblyReason::kForceOverload ? 1 : 0;
    }
    EXPECT_GE(overloaded, 1u);  // the wedged one (others may overload and be withdrawn)
    EXPECT_EQ(w.rows.back().record.outcome, protocol::AssemblyOutcome::kInserted);
    // The learner's console shows the restart: a second `start` for the rest.
    const std::size_t first = w.learner_console.find("started a series of 4 assemblies");
    ASSERT_NE(first, std::string::npos);
    EXPECT_NE(w.learner_console.find("started a series of ", first + 1), std::string::npos);
}

TEST(CellSeries, APegThatWedgesInEveryAssemblyEndsTheSeries) {
    const Watched w =
        run_watched(6, with_fault([](engine::FaultInjector& f) { f.jam_peg(kJamAt, 1000); }));
    EXPECT_FALSE(w.outcome.completed);
    EXPECT_GE(w.outcome.pegs_freed, 1u);
    EXPECT_LE(w.outcome.pegs_freed, 2u);  // never a third time: that ends it
    EXPECT_LT(w.rows.size(), 6u);
    // Either the third wedge in a row ends it, or the restart after a freed peg finds
    // force_io's abort latched again and its offset reset unanswered.
    EXPECT_TRUE(w.outcome.error.find("wedged in 3 assemblies in a row") != std::string::npos ||
                w.outcome.error.find("no answer") != std::string::npos)
        << w.outcome.error;
}

// A peg wedged so hard it overloads the sensor standing: every reset trips the servo
// again and no withdraw can start; the operator ends the learner's wait, frees the peg
// and the series goes on.
TEST(CellSeries, APegStuckEvenAtRestIsFreedAndTheSeriesGoesOn) {
    const Watched w =
        run_watched(4, with_fault([](engine::FaultInjector& f) { f.jam_peg(kJamAt, 1, true); }));
    ASSERT_TRUE(w.outcome.completed) << w.outcome.error;
    EXPECT_EQ(w.outcome.pegs_freed, 1u);
    ASSERT_EQ(w.operator_lines.size(), 1u);
    EXPECT_NE(w.operator_lines[0].find("servo resets"), std::string::npos) << w.operator_lines[0];
    EXPECT_EQ(w.rows.size(), 4u);
}

// A sensor stuck at full scale is no wedge: freeing the peg does not help, and the series
// ends with the learner's reason.
TEST(CellSeries, ASensorStuckAtFullScaleEndsTheSeries) {
    const Watched w =
        run_watched(4, with_fault([](engine::FaultInjector& f) { f.saturate_jr3(kJamAt, 2); }));
    EXPECT_FALSE(w.outcome.completed);
    EXPECT_NE(w.outcome.error.find("saturated"), std::string::npos) << w.outcome.error;
}

// The engine's watchdog sees the hung image; the series ends saying which.
TEST(CellSeries, ABoardThatStopsAnsweringEndsTheSeries) {
    const Watched w = run_watched(4, with_fault([](engine::FaultInjector& f) {
                                      f.stall_image(kJamAt, hal::BoardId::kServo);
                                  }));
    EXPECT_FALSE(w.outcome.completed);
    EXPECT_NE(w.outcome.error.find("image 'servo' on the servo board made no progress"),
              std::string::npos)
        << w.outcome.error;
}

}  // namespace
}  // namespace mitpar::cell

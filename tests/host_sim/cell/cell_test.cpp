// The cell's host side with a stand-in learner: console round trips, the assembly log
// from the memory board, the part change on every kStarted.
#include "host_sim/cell/cell.hpp"

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "host_sim/cell/native_engine.hpp"
#include "host_sim/plant/presets.hpp"
#include "tests/host_sim/cell/script_images.hpp"

namespace mitpar::cell {
namespace {

using engine::kMillisecond;
using engine::kSecond;

struct Recorder final : AssemblyLogListener {
    void on_assembly(const protocol::AssemblyRecord& record) override { records.push_back(record); }
    void on_branch_point(const protocol::BranchPointRecord&) override { ++points; }
    void on_probe(const protocol::ProbeRecord& record) override { probes.push_back(record); }
    std::vector<protocol::AssemblyRecord> records;
    std::vector<protocol::ProbeRecord> probes;
    unsigned points = 0;
};

CellConfig script_config(std::uint64_t seed = 1) {
    CellConfig config;
    config.plant = plant::preset("coke_can");
    config.seed = seed;
    config.command_timeout = kSecond;
    config.engine = native_engine({}, &test::script_images);
    return config;
}

TEST(Cell, ConsoleCommandReturnsTheAnswerWithoutThePrompt) {
    Cell cell(script_config());
    EXPECT_EQ(cell.command(hal::BoardId::kLearner, "status"), "idle, 0 assemblies\n");
    EXPECT_EQ(cell.command(hal::BoardId::kLearner, "bogus"), "error: unknown command\n");
}

TEST(Cell, AConsoleSinkTakesWhatWasReadAndTheConsoleKeepsOnlyItsPrompt) {
    Cell plain(script_config());
    Cell sunk(script_config());
    std::string taken;
    sunk.set_console_sink([&](hal::BoardId board, std::string_view text) {
        EXPECT_EQ(board, hal::BoardId::kLearner);
        taken.append(text);
    });
    for (Cell* cell : {&plain, &sunk}) {
        for (int i = 0; i < 50; ++i) {
            EXPECT_EQ(cell->command(hal::BoardId::kLearner, "status"), "idle, 0 assemblies\n");
        }
    }
    // Nothing is lost: what the sink took and what is left are all the board printed.
    EXPECT_EQ(taken + sunk.engine().console(hal::BoardId::kLearner),
              plain.engine().console(hal::BoardId::kLearner));
    EXPECT_EQ(sunk.engine().console(hal::BoardId::kLearner), kDefaultPrompts[2]);
    EXPECT_EQ(sunk.cage().console(hal::BoardId::kLearner).discarded(), taken.size());
}

TEST(Cell, BoardThatNeverAnswersIsNamed) {
    Cell cell(script_config());
    try {
        cell.command(hal::BoardId::kLearner, "mute");
        FAIL() << "no error";
    } catch (const CellError& e) {
        EXPECT_NE(std::string(e.what()).find("learner board did not answer `mute`"),
                  std::string::npos)
            << e.what();
    }
    // A board without an image has no prompt either.
    EXPECT_THROW(cell.command(hal::BoardId::kServo, "status"), CellError);
}

TEST(Cell, LogRecordsReachTheListenerInOrder) {
    Cell cell(script_config());
    Recorder recorder;
    cell.set_log_listener(&recorder);
    cell.command(hal::BoardId::kLearner, "start 3");
    const auto result =
        cell.run_until(cell.now() + 5 * kSecond, [&] { return recorder.records.size() == 6; });
    ASSERT_EQ(result.reason, engine::StopReason::kCondition) << result.message;
    for (std::size_t i = 0; i < 6; ++i) {
        EXPECT_EQ(recorder.records[i].number, i / 2 + 1);
        EXPECT_EQ(recorder.records[i].outcome, i % 2 == 0 ? protocol::AssemblyOutcome::kStarted
                                                          : protocol::AssemblyOutcome::kInserted);
    }
    EXPECT_EQ(cell.parts().assemblies(), 3u);
    EXPECT_EQ(cell.log().ring_stats().lost, 0u);
}

TEST(Cell, EveryAssemblyGetsAFreshSeededHoleOnceThePegIsClear) {
    std::vector<plant::InitialErrors> first;
    for (int run = 0; run < 2; ++run) {
        CellConfig config = script_config(7);
        config.plant.model.hole.width = 10.0;  // a peg that hangs in it touches nothing
        Cell cell(config);
        cell.cage().plant().axis(hal::Axis::kZ).set_position(-1.0);
        cell.command(hal::BoardId::kLearner, "start 3");
        std::vector<plant::InitialErrors> seen;
        for (int i = 0; i < 3; ++i) {
            cell.run_until(cell.now() + kSecond,
                           [&] { return cell.parts().assemblies() > seen.size(); });
            // No hole until the peg rises clear of where the new one will stand.
            EXPECT_FALSE(cell.cage().plant().hole_present()) << "assembly " << i;
            cell.cage().plant().axis(hal::Axis::kZ).set_position(5.0);
            cell.run_until(cell.now() + 2 * kMillisecond);
            EXPECT_TRUE(cell.cage().plant().hole_present());
            cell.cage().plant().axis(hal::Axis::kZ).set_position(-1.0);
            seen.push_back(cell.parts().current().errors);
        }
        EXPECT_NE(seen[0].theta, seen[1].theta);
        if (run == 0) {
            first = seen;
        } else {
            for (std::size_t i = 0; i < seen.size(); ++i) {
                EXPECT_EQ(seen[i].theta, first[i].theta);
                EXPECT_EQ(seen[i].x, first[i].x);
            }
        }
    }
    Cell other(script_config(8));
    other.command(hal::BoardId::kLearner, "start 1");
    other.run_until(other.now() + kSecond, [&] { return other.parts().assemblies() == 1; });
    EXPECT_NE(other.parts().current().errors.theta, first[0].theta);
}

// A probe approach's kStarted presents the hole its runner asked for (no draw, no assembly
// counted), under the same rule: once the peg is clear of it.
TEST(Cell, EveryProbeApproachGetsTheProbeHoleOnceThePegIsClear) {
    CellConfig config = script_config(7);
    config.plant.model.hole.width = 10.0;  // a peg that hangs in it touches nothing
    Cell cell(config);
    Recorder recorder;
    cell.set_log_listener(&recorder);
    const plant::InitialErrors hole{0.05, -0.2};
    cell.set_probe_hole(hole);
    cell.cage().plant().axis(hal::Axis::kZ).set_position(-1.0);
    cell.command(hal::BoardId::kLearner, "probe 2");
    for (std::size_t i = 0; i < 2; ++i) {
        cell.run_until(cell.now() + kSecond, [&] { return recorder.probes.size() > 2 * i; });
        EXPECT_FALSE(cell.cage().plant().hole_present()) << "approach " << i;
        cell.cage().plant().axis(hal::Axis::kZ).set_position(5.0);
        cell.run_until(cell.now() + 2 * kMillisecond);
        EXPECT_TRUE(cell.cage().plant().hole_present());
        EXPECT_EQ(cell.parts().current().errors.theta, hole.theta);
        EXPECT_EQ(cell.parts().current().errors.x, hole.x);
        cell.cage().plant().axis(hal::Axis::kZ).set_position(-1.0);
    }
    cell.run_until(cell.now() + kSecond, [&] { return recorder.probes.size() == 4; });
    ASSERT_EQ(recorder.probes.size(), 4u);
    EXPECT_EQ(recorder.probes[0].outcome, protocol::ProbeOutcome::kStarted);
    EXPECT_EQ(recorder.probes[3].number, 2u);
    EXPECT_EQ(recorder.probes[3].outcome, protocol::ProbeOutcome::kReachedLimit);
    EXPECT_TRUE(recorder.records.empty());
    EXPECT_EQ(cell.parts().assemblies(), 0u);
    EXPECT_EQ(cell.log().stats().probe_records, 4u);
    EXPECT_EQ(cell.log().stats().undecodable, 0u);
}

}  // namespace
}  // namespace mitpar::cell

// The cell on the emulated engine: the cross-built images boot on the three emulated
// 68020s, the cell finds each ready and reads the assembly log through the host's
// byte-swapped view of the memory board, and every board answers at its console as on
// the native engine.
#include "host_sim/cell/emulated_engine.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "board/cage/cage_table.hpp"
#include "hal/messaging/shared_block.hpp"
#include "host_sim/cell/cell.hpp"
#include "host_sim/plant/presets.hpp"
#include "tests/host_sim/emulated/product_images.hpp"

namespace mitpar::cell {
namespace {

namespace images = emulated::testing;

CellConfig emulated_config() {
    CellConfig config;
    config.plant = plant::preset("coke_can");
    config.seed = 1;
    config.engine = emulated_engine(images::image_dir());
    return config;
}

TEST(EmulatedEngine, TheImagesBootReadyAndEveryBoardAnswersAtItsConsole) {
    ASSERT_TRUE(images::images_built());
    Cell cell(emulated_config());
    for (const hal::BoardId board : hal::kBoards) {
        EXPECT_TRUE(cell.engine().ready(board)) << hal::to_string(board);
        const std::string answer = cell.command(board, "status");
        EXPECT_FALSE(answer.empty()) << hal::to_string(board);
        EXPECT_EQ(answer.rfind("error:", 0), std::string::npos) << answer;
    }
    // The learner formats the memory board at its start: the host reads its magic word
    // the right way round and attaches to the log ring.
    EXPECT_EQ(cell.engine().host_view_of_memory_board().load(0), hal::messaging::kBlockMagic);
    cell.run_until(cell.now() + engine::kMillisecond);
    EXPECT_TRUE(cell.log().attached());
}

TEST(EmulatedEngine, ItsTimingNamesEveryImageAndTheServoTick) {
    ASSERT_TRUE(images::images_built());
    Cell cell(emulated_config());
    cell.run_until(cell.now() + 50 * engine::kMillisecond);
    const auto timing = nlohmann::json::parse(cell.engine().timing_json(0));
    ASSERT_EQ(timing["images"].size(), hal::kBoardCount);
    const auto& servo = timing["images"][0];
    EXPECT_EQ(servo["board"], "servo");
    EXPECT_LT(servo["stack"]["high_water_bytes"].get<unsigned>(),
              servo["stack"]["size_bytes"].get<unsigned>());
    bool tick_seen = false;
    for (const auto& entry : servo["interrupts"]) {
        if (entry["source"] == "servo tick (MVME340 timer)") {
            tick_seen = true;
            EXPECT_GE(entry["runs"].get<unsigned>(), 40u);  // 1 kHz over 50 ms, after the boot
            EXPECT_EQ(entry["period_us"], 1000);
            EXPECT_GE(entry["worst_case_cycles"]["max"].get<unsigned>(),
                      entry["cycles"]["max"].get<unsigned>());
        }
    }
    EXPECT_TRUE(tick_seen) << timing.dump(2);
    // The learner's decision is timed from its ELF file's symbols over the run (no branch
    // point yet: no calls) and by the decision probe at fixed table sizes.
    const auto& decision = timing["learner_decision"];
    EXPECT_EQ(decision["in_this_run"]["runs"], 0) << decision.dump(2);
    ASSERT_EQ(decision["decision_probe"].size(), 2u) << decision.dump(2);
    EXPECT_EQ(decision["decision_probe"][0]["table_states"], 300);
    EXPECT_GT(decision["decision_probe"][0]["cycles"]["max"].get<unsigned>(), 0u);
}

TEST(EmulatedEngine, AStalledCpuRunsNoInstructionsUntilItResumes) {
    ASSERT_TRUE(images::images_built());
    Cell cell(emulated_config());
    auto& engine = dynamic_cast<EmulatedEngine&>(cell.engine());
    emulated::EmulatedCpu& learner = engine.emulated().cpu(hal::BoardId::kLearner);
    const engine::SimTime stall_at = cell.now() + engine::kMillisecond;
    engine.faults().stall_image(stall_at, hal::BoardId::kLearner);
    engine.faults().resume_image(stall_at + 10 * engine::kMillisecond, hal::BoardId::kLearner);
    cell.run_until(stall_at + engine::kMillisecond);
    const std::uint64_t stalled_at = learner.stats().instructions;
    cell.run_until(stall_at + 9 * engine::kMillisecond);
    EXPECT_EQ(learner.stats().instructions, stalled_at);
    cell.run_until(stall_at + 12 * engine::kMillisecond);
    EXPECT_GT(learner.stats().instructions, stalled_at);
}

TEST(EmulatedEngine, AMissingImageIsNamed) {
    CellConfig config = emulated_config();
    config.engine = emulated_engine("/nonexistent/images");
    try {
        Cell cell(config);
        ADD_FAILURE() << "the cell came up without images";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("servo.srec"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace mitpar::cell

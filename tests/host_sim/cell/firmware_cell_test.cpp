// The cell with the firmware images: every board's console answers like a terminal.
#include <gtest/gtest.h>

#include "host_sim/cell/cell.hpp"
#include "host_sim/cell/native_engine.hpp"
#include "host_sim/plant/presets.hpp"

namespace mitpar::cell {
namespace {

CellConfig firmware_config(std::uint64_t seed = 1) {
    CellConfig config;
    config.plant = plant::preset("coke_can");
    config.seed = seed;
    config.engine = native_engine();
    return config;
}

TEST(FirmwareCell, EveryBoardAnswersStatusAtItsConsole) {
    Cell cell(firmware_config());
    for (const hal::BoardId board : hal::kBoards) {
        const std::string answer = cell.command(board, "status");
        EXPECT_FALSE(answer.empty()) << hal::to_string(board);
        EXPECT_EQ(answer.rfind("error:", 0), std::string::npos) << answer;
        // A second command still finds the board at its prompt.
        EXPECT_FALSE(cell.command(board, "status").empty());
    }
}

}  // namespace
}  // namespace mitpar::cell

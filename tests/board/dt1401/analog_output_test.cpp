#include "board/dt1401/analog_output.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "board/cage/cage_table.hpp"
#include "host_sim/devices/dt1401_model.hpp"
#include "host_sim/devices/model_bus.hpp"
#include "host_sim/devices/recording_bus.hpp"

namespace mitpar::board::dt1401 {
namespace {

using hal::Status;

class AnalogOutputTest : public ::testing::Test {
  protected:
    AnalogOutputTest() { bus_.map(cage::kDt1401Config.base, kWindowSize, board_); }

    devices::ModelBus bus_;
    devices::Dt1401Model board_;
};

TEST_F(AnalogOutputTest, EachDacIsOneWordWriteInTheBoardsCoding) {
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    Dt1401AnalogOutput dac(recorder, cage::kDt1401Config);
    ASSERT_EQ(dac.write(1, -512), Status::kOk);
    ASSERT_EQ(dac.write(0, kCounts12Max), Status::kOk);
    const std::vector<devices::Access> expected = {
        devices::write_access(devices::AccessSize::kWord, cage::kDt1401Config.base + reg::kDac0 + 2,
                              from_signed12(-512, kCoding)),
        devices::write_access(devices::AccessSize::kWord, cage::kDt1401Config.base + reg::kDac0,
                              from_signed12(kCounts12Max, kCoding)),
    };
    EXPECT_EQ(recorder.log(), expected);
    EXPECT_EQ(board_.dac_counts(1), -512);
    EXPECT_NEAR(board_.dac_volts(1), -2.5, 1e-9);
    EXPECT_EQ(board_.dac_counts(0), kCounts12Max);
}

TEST_F(AnalogOutputTest, RefusesOutOfRangeCountsAndChannels) {
    Dt1401AnalogOutput dac(bus_, cage::kDt1401Config);
    EXPECT_EQ(dac.write(0, kCounts12Max + 1), Status::kInvalidArgument);
    EXPECT_EQ(dac.write(0, kCounts12Min - 1), Status::kInvalidArgument);
    EXPECT_EQ(dac.write(kDacChannels, 0), Status::kInvalidArgument);
    EXPECT_EQ(board_.dac_counts(0), kCounts12Min);  // untouched: code 0
}

TEST_F(AnalogOutputTest, AbsentBoardIsABusError) {
    devices::ModelBus empty;
    Dt1401AnalogOutput dac(empty, cage::kDt1401Config);
    EXPECT_EQ(dac.write(0, 0), Status::kBusError);
}

}  // namespace
}  // namespace mitpar::board::dt1401

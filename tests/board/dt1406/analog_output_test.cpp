#include "board/dt1406/analog_output.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "board/cage/cage_table.hpp"
#include "host_sim/devices/dt1406_model.hpp"
#include "host_sim/devices/model_bus.hpp"
#include "host_sim/devices/recording_bus.hpp"

namespace mitpar::board::dt1406 {
namespace {

using hal::Status;

class Dt1406Test : public ::testing::Test {
  protected:
    Dt1406Test() { bus_.map(cage::kDt1406Config.base, kWindowSize, board_); }

    devices::ModelBus bus_;
    devices::Dt1406Model board_;
};

TEST_F(Dt1406Test, EachChannelIsOneWordWriteToItsOwnRegister) {
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    Dt1406AnalogOutput dac(recorder, cage::kDt1406Config);
    std::vector<devices::Access> expected;
    for (unsigned channel = 0; channel < kChannels; ++channel) {
        const auto counts = static_cast<std::int16_t>(300 * channel - 1000);
        ASSERT_EQ(dac.write(channel, counts), Status::kOk);
        expected.push_back(devices::write_access(
            devices::AccessSize::kWord, cage::kDt1406Config.base + reg::kDac0 + 2 * channel,
            from_signed12(counts, kCoding)));
    }
    EXPECT_EQ(recorder.log(), expected);
    for (unsigned channel = 0; channel < kChannels; ++channel) {
        EXPECT_EQ(board_.counts(channel), static_cast<std::int16_t>(300 * channel - 1000));
    }
    EXPECT_NEAR(board_.volts(0), -1000 * 20.0 / 4096, 1e-9);
}

TEST_F(Dt1406Test, InitCommandsZeroOnEveryChannel) {
    Dt1406AnalogOutput dac(bus_, cage::kDt1406Config);
    ASSERT_EQ(dac.write(5, 1234), Status::kOk);
    ASSERT_EQ(dac.init(), Status::kOk);
    for (unsigned channel = 0; channel < kChannels; ++channel) {
        EXPECT_EQ(board_.counts(channel), 0);
        EXPECT_DOUBLE_EQ(board_.volts(channel), 0.0);
    }
}

TEST_F(Dt1406Test, RefusesBadArgumentsAndReportsAnAbsentBoard) {
    Dt1406AnalogOutput dac(bus_, cage::kDt1406Config);
    EXPECT_EQ(dac.write(kChannels, 0), Status::kInvalidArgument);
    EXPECT_EQ(dac.write(0, 2048), Status::kInvalidArgument);
    EXPECT_EQ(board_.writes(0), 0u);
    devices::ModelBus empty;
    Dt1406AnalogOutput absent(empty, cage::kDt1406Config);
    EXPECT_EQ(absent.init(), Status::kBusError);
    EXPECT_EQ(absent.channel_count(), kChannels);
}

}  // namespace
}  // namespace mitpar::board::dt1406

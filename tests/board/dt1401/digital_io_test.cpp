#include "board/dt1401/digital_io.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "board/cage/cage_table.hpp"
#include "host_sim/devices/dt1401_model.hpp"
#include "host_sim/devices/model_bus.hpp"
#include "host_sim/devices/recording_bus.hpp"

namespace mitpar::board::dt1401 {
namespace {

using devices::AccessSize;
using devices::write_access;
using hal::Status;

constexpr std::uint16_t kAmplifierLines = 0x003F;  // the six axes' enables, lines 0-5

class DigitalIoTest : public ::testing::Test {
  protected:
    DigitalIoTest() { bus_.map(cage::kDt1401Config.base, kWindowSize, board_); }

    devices::ModelBus bus_;
    devices::Dt1401Model board_;
};

TEST_F(DigitalIoTest, InitDrivesOutputsLowBeforeMakingThemOutputs) {
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    Dt1401DigitalIo dio(recorder, cage::kDt1401Config);
    ASSERT_EQ(dio.init(), Status::kOk);
    const std::vector<devices::Access> expected = {
        write_access(AccessSize::kWord, cage::kDt1401Config.base + reg::kDigitalOut, 0),
        write_access(AccessSize::kWord, cage::kDt1401Config.base + reg::kDigitalDirection,
                     cage::kDt1401OutputLines),
    };
    EXPECT_EQ(recorder.log(), expected);
    EXPECT_EQ(board_.direction(), cage::kDt1401OutputLines);
    EXPECT_EQ(board_.driven_lines(), 0);
}

TEST_F(DigitalIoTest, MaskedWritesChangeOnlyTheirLinesWithOneBusWriteEach) {
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    Dt1401DigitalIo dio(recorder, cage::kDt1401Config);
    ASSERT_EQ(dio.init(), Status::kOk);
    ASSERT_EQ(dio.write_outputs(kAmplifierLines, kAmplifierLines), Status::kOk);
    ASSERT_EQ(dio.write_outputs(0x0080, 0xFFFF), Status::kOk);
    ASSERT_EQ(dio.write_outputs(0x0004, 0), Status::kOk);  // axis Z amplifier off
    EXPECT_EQ(board_.driven_lines(), (kAmplifierLines | 0x0080) & ~0x0004);
    for (const auto& access : recorder.log()) {
        EXPECT_EQ(access.kind, devices::Access::Kind::kWrite);  // never read back over VME
    }
}

TEST_F(DigitalIoTest, InputLinesCannotBeDrivenAndReadBackTheirLevels) {
    Dt1401DigitalIo dio(bus_, cage::kDt1401Config);
    ASSERT_EQ(dio.init(), Status::kOk);
    EXPECT_EQ(dio.write_outputs(0x0100, 0x0100), Status::kInvalidArgument);
    board_.set_external_lines(0xA5FF);
    ASSERT_EQ(dio.write_outputs(0x0003, 0x0001), Status::kOk);
    std::uint16_t levels = 0;
    ASSERT_EQ(dio.read_inputs(levels), Status::kOk);
    EXPECT_EQ(levels, 0xA501);
}

}  // namespace
}  // namespace mitpar::board::dt1401

#include "board/ironics_iv3273/system_controller.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "board/cage/cage_table.hpp"
#include "host_sim/devices/iv3273_model.hpp"
#include "host_sim/devices/model_bus.hpp"
#include "host_sim/devices/recording_bus.hpp"

namespace mitpar::board::iv3273 {
namespace {

using devices::AccessSize;

std::uint32_t at(unsigned reg) {
    return cage::kSystemControllerConfig.base + kLane.offset_of(reg);
}

class SystemControllerTest : public ::testing::Test {
  protected:
    SystemControllerTest() {
        bus_.map(cage::kSystemControllerConfig.base, kWindowSize, model_);
        bus_.set_fault_listener(&model_);
    }

    devices::ModelBus bus_;
    devices::Iv3273Model model_;
};

TEST_F(SystemControllerTest, ChoosesTheShortestTabledPeriodThatIsLongEnough) {
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    SystemController controller(recorder, cage::kSystemControllerConfig);
    std::uint32_t chosen = 0;
    ASSERT_EQ(controller.enable_bus_timeout(kTimeoutPeriodUs[1] - 1, chosen), hal::Status::kOk);
    EXPECT_EQ(chosen, kTimeoutPeriodUs[1]);
    const std::vector<devices::Access> expected = {
        devices::write_access(AccessSize::kByte, at(reg::kTimerControl), kTimerEnable | 1),
    };
    EXPECT_EQ(recorder.log(), expected);
    EXPECT_TRUE(model_.timer_enabled());
    EXPECT_EQ(model_.timeout_period_us(), chosen);

    ASSERT_EQ(controller.enable_bus_timeout(kTimeoutPeriodUs[0], chosen), hal::Status::kOk);
    EXPECT_EQ(chosen, kTimeoutPeriodUs[0]);
    EXPECT_EQ(controller.enable_bus_timeout(kTimeoutPeriodUs[3] + 1, chosen),
              hal::Status::kInvalidArgument);
    ASSERT_EQ(controller.disable_bus_timeout(), hal::Status::kOk);
    EXPECT_FALSE(model_.timer_enabled());
}

TEST_F(SystemControllerTest, NamesTheFirstStalledCycleAndCountsLaterOnes) {
    SystemController controller(bus_, cage::kSystemControllerConfig);
    std::uint32_t chosen = 0;
    ASSERT_EQ(controller.enable_bus_timeout(kDefaultTimeoutUs, chosen), hal::Status::kOk);

    BusErrorReport report;
    ASSERT_EQ(controller.read_bus_error(report), hal::Status::kOk);
    EXPECT_FALSE(report.timed_out);

    const std::uint32_t stalled = cage::local_a16(0x8123);  // no board answers there
    bus_.write16(stalled, 0);
    bus_.read16(stalled + 0x100);
    EXPECT_TRUE(bus_.take_bus_error());

    ASSERT_EQ(controller.read_bus_error(report), hal::Status::kOk);
    EXPECT_TRUE(report.timed_out);
    EXPECT_TRUE(report.more_than_one);
    EXPECT_EQ(report.address, stalled);
    EXPECT_TRUE(report.write);

    ASSERT_EQ(controller.clear_bus_error(), hal::Status::kOk);
    ASSERT_EQ(controller.read_bus_error(report), hal::Status::kOk);
    EXPECT_FALSE(report.timed_out);
    EXPECT_FALSE(report.more_than_one);
}

TEST_F(SystemControllerTest, NothingIsLatchedWhileTheTimerIsOff) {
    SystemController controller(bus_, cage::kSystemControllerConfig);
    bus_.read8(0x100);
    EXPECT_TRUE(bus_.take_bus_error());  // the model bus still flags it
    BusErrorReport report;
    ASSERT_EQ(controller.read_bus_error(report), hal::Status::kOk);
    EXPECT_FALSE(report.timed_out);
    EXPECT_EQ(model_.timeout_count(), 0u);
}

TEST_F(SystemControllerTest, AnAbsentControllerIsReportedAsABusError) {
    devices::ModelBus empty;
    SystemController controller(empty, cage::kSystemControllerConfig);
    BusErrorReport report;
    EXPECT_EQ(controller.read_bus_error(report), hal::Status::kBusError);
}

}  // namespace
}  // namespace mitpar::board::iv3273

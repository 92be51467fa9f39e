// Model behaviour the driver tests do not reach: fault paths and latch details a
// later emulator relies on.
#include <gtest/gtest.h>

#include <stdexcept>

#include "board/dt1401/board_table.hpp"
#include "board/ironics_iv3201a/board_table.hpp"
#include "host_sim/devices/dt1401_model.hpp"
#include "host_sim/devices/iv3201a_mailbox_model.hpp"
#include "host_sim/devices/model_bus.hpp"

namespace mitpar::devices {
namespace {

namespace dt = board::dt1401;
namespace mb = board::iv3201a::mailbox;

TEST(Dt1401Model, StartingWhileBusyIsAnOverrunAndReadingDataClearsDone) {
    Dt1401Model adc(3);
    ModelBus bus;
    bus.map(0, dt::kWindowSize, adc);
    bus.write16(dt::reg::kAdcChannelGain, 0);
    bus.write16(dt::reg::kAdcChannelGain, 1);
    EXPECT_EQ(bus.read16(dt::reg::kAdcStatus) & (dt::kStatusBusy | dt::kStatusError),
              dt::kStatusBusy | dt::kStatusError);
    adc.advance(3);
    EXPECT_NE(bus.read16(dt::reg::kAdcStatus) & dt::kStatusDone, 0);
    bus.read16(dt::reg::kAdcData);
    EXPECT_EQ(bus.read16(dt::reg::kAdcStatus) & dt::kStatusDone, 0);
    bus.write16(dt::reg::kAdcStatus, dt::kControlClearError);
    EXPECT_EQ(bus.read16(dt::reg::kAdcStatus) & dt::kStatusError, 0);
    EXPECT_EQ(adc.conversions(), 1u);
}

TEST(Dt1401Model, RejectsChannelsItDoesNotHave) {
    Dt1401Model adc;
    EXPECT_THROW(adc.set_input_volts(dt::kAdcChannels, 0.0), std::out_of_range);
    EXPECT_THROW(static_cast<void>(adc.dac_counts(dt::kDacChannels)), std::out_of_range);
}

TEST(Iv3201aMailboxModel, SecondRingBeforeTheClearIsFlaggedAndReadsDoNotRing) {
    Iv3201aMailboxModel mailbox;
    ModelBus bus;
    bus.map(0x0, 0x10, mailbox.local());
    bus.map(0x100, 1, mailbox.vme());
    bus.read8(0x100);
    EXPECT_FALSE(mailbox.pending());
    bus.write8(0x100, mb::kRingValue);
    bus.write8(0x100, mb::kRingValue);
    const std::uint32_t status = mb::kLane.offset_of(mb::reg::kStatus);
    EXPECT_EQ(bus.read8(status), mb::kStatusPending | mb::kStatusRungAgain);
    bus.write8(status, mb::kStatusPending);
    EXPECT_EQ(bus.read8(status), mb::kStatusRungAgain);
    EXPECT_EQ(mailbox.ring_count(), 2u);
}

TEST(Iv3201aMailboxModel, RequestLineFollowsAnEnabledPendingDoorbell) {
    Iv3201aMailboxModel mailbox;
    ModelBus bus;
    bus.map(0x0, 0x10, mailbox.local());
    bus.map(0x100, 1, mailbox.vme());
    std::uint32_t lines = 0;
    mailbox.connect_irq(lines, 3);
    const std::uint32_t control = mb::kLane.offset_of(mb::reg::kControl);
    const std::uint32_t status = mb::kLane.offset_of(mb::reg::kStatus);
    bus.write8(0x100, mb::kRingValue);
    EXPECT_EQ(lines, 0u);  // pending, not enabled
    bus.write8(control, mb::kControlEnable | 2);
    EXPECT_EQ(lines, 1u << 3);
    EXPECT_TRUE(mailbox.irq_asserted());
    bus.write8(status, mb::kStatusPending);
    EXPECT_EQ(lines, 0u);
    bus.write8(0x100, mb::kRingValue);
    EXPECT_EQ(lines, 1u << 3);
    EXPECT_THROW(mailbox.connect_irq(lines, 4), std::logic_error);
}

}  // namespace
}  // namespace mitpar::devices

#include "board/ironics_iv3201a/location_monitor_mailbox.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "board/cage/cage_table.hpp"
#include "host_sim/devices/iv3201a_mailbox_model.hpp"
#include "host_sim/devices/model_bus.hpp"
#include "host_sim/devices/recording_bus.hpp"

namespace mitpar::board::iv3201a {
namespace {

using devices::AccessSize;
using devices::write_access;
using hal::BoardId;

// The servo board's view: its own mailbox registers locally, every board's mailbox
// (its own included) through the A16 window.
class MailboxTest : public ::testing::Test {
  protected:
    MailboxTest() {
        bus_.map(mailbox::kLocalBase, 0x10, boards_[0].local());
        for (unsigned b = 0; b < hal::kBoardCount; ++b) {
            bus_.map(cage::local_a16(cage::kMailboxA16Address[b]), 1, boards_[b].vme());
        }
    }

    static std::uint32_t local(unsigned reg) {
        return mailbox::kLocalBase + mailbox::kLane.offset_of(reg);
    }

    devices::ModelBus bus_;
    devices::Iv3201aMailboxModel boards_[hal::kBoardCount];
};

void count_call(void* context) {
    ++*static_cast<int*>(context);
}

TEST_F(MailboxTest, InitSetsVectorClearsStaleDoorbellThenEnablesAtTheTabledLevel) {
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    LocationMonitorMailbox mailbox_driver(recorder, cage::mailbox_config());
    ASSERT_EQ(mailbox_driver.init(), hal::Status::kOk);

    const std::uint8_t clear = mailbox::kStatusPending | mailbox::kStatusRungAgain;
    const std::vector<devices::Access> expected = {
        write_access(AccessSize::kByte, local(mailbox::reg::kVector), mailbox::kVector),
        write_access(AccessSize::kByte, local(mailbox::reg::kStatus), clear),
        write_access(AccessSize::kByte, local(mailbox::reg::kControl),
                     mailbox::kControlEnable | irq_level::kMailbox),
    };
    EXPECT_EQ(recorder.log(), expected);
    EXPECT_EQ(boards_[0].vector(), mailbox::kVector);
    EXPECT_EQ(boards_[0].irq_level(), irq_level::kMailbox);
}

TEST_F(MailboxTest, RingIsOneByteWriteToThePeersA16Address) {
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    LocationMonitorMailbox mailbox_driver(recorder, cage::mailbox_config());
    ASSERT_EQ(mailbox_driver.ring(BoardId::kLearner), hal::Status::kOk);

    const std::vector<devices::Access> expected = {
        write_access(AccessSize::kByte,
                     kVmeA16LocalBase + cage::kMailboxA16Address[hal::index_of(BoardId::kLearner)],
                     mailbox::kRingValue),
    };
    EXPECT_EQ(recorder.log(), expected);
    EXPECT_TRUE(boards_[hal::index_of(BoardId::kLearner)].pending());
    EXPECT_FALSE(boards_[hal::index_of(BoardId::kForceIo)].pending());
}

TEST_F(MailboxTest, DoorbellRaisesTheInterruptAndHandlingClearsItAndCallsTheHandlerOnce) {
    LocationMonitorMailbox mailbox_driver(bus_, cage::mailbox_config());
    int calls = 0;
    mailbox_driver.on_doorbell(count_call, &calls);
    ASSERT_EQ(mailbox_driver.init(), hal::Status::kOk);
    EXPECT_FALSE(boards_[0].irq_asserted());

    ASSERT_EQ(mailbox_driver.ring(BoardId::kServo), hal::Status::kOk);  // loop-back
    ASSERT_TRUE(boards_[0].irq_asserted());
    mailbox_driver.handle_interrupt();
    EXPECT_FALSE(boards_[0].irq_asserted());
    EXPECT_EQ(calls, 1);
}

TEST_F(MailboxTest, DisabledMailboxLatchesTheDoorbellWithoutInterrupting) {
    LocationMonitorMailbox mailbox_driver(bus_, cage::mailbox_config());
    ASSERT_EQ(mailbox_driver.ring(BoardId::kServo), hal::Status::kOk);
    EXPECT_TRUE(boards_[0].pending());
    EXPECT_FALSE(boards_[0].irq_asserted());
}

TEST_F(MailboxTest, ShutdownTurnsTheInterruptOffAndClearsAPendingDoorbell) {
    LocationMonitorMailbox mailbox_driver(bus_, cage::mailbox_config());
    ASSERT_EQ(mailbox_driver.init(), hal::Status::kOk);
    ASSERT_EQ(mailbox_driver.ring(BoardId::kServo), hal::Status::kOk);
    ASSERT_TRUE(boards_[0].irq_asserted());
    ASSERT_EQ(mailbox_driver.shutdown(), hal::Status::kOk);
    EXPECT_FALSE(boards_[0].irq_asserted());
    EXPECT_FALSE(boards_[0].pending());
    ASSERT_EQ(mailbox_driver.ring(BoardId::kServo), hal::Status::kOk);  // rung after leaving
    EXPECT_FALSE(boards_[0].irq_asserted());
}

TEST_F(MailboxTest, RingingAnAbsentBoardIsABusError) {
    MailboxConfig config = cage::mailbox_config();
    config.ring_address[hal::index_of(BoardId::kForceIo)] = a16_local(0x0F01);  // nobody there
    LocationMonitorMailbox mailbox_driver(bus_, config);
    EXPECT_EQ(mailbox_driver.ring(BoardId::kForceIo), hal::Status::kBusError);
    EXPECT_EQ(mailbox_driver.ring(BoardId::kLearner), hal::Status::kOk);
    EXPECT_EQ(mailbox_driver.ring(static_cast<BoardId>(hal::kBoardCount)),
              hal::Status::kInvalidArgument);
}

}  // namespace
}  // namespace mitpar::board::iv3201a

#include "board/ironics_iv3201a/duart_console.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "host_sim/devices/mc68681_model.hpp"
#include "host_sim/devices/model_bus.hpp"
#include "host_sim/devices/recording_bus.hpp"

namespace mitpar::board::iv3201a {
namespace {

using devices::AccessSize;
using devices::write_access;

constexpr std::uint32_t kBase = kDuartBase;

std::uint32_t at(unsigned reg) {
    return kBase + duart::kLane.offset_of(reg);
}

class DuartConsoleTest : public ::testing::Test {
  protected:
    DuartConsoleTest() { bus_.map(kBase, 0x40, duart_); }

    devices::ModelBus bus_;
    devices::Mc68681Model duart_;
};

TEST_F(DuartConsoleTest, InitWritesTheMc68681SequenceOnTheOddByteLane) {
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    DuartConsole console(recorder, kBase);
    console.init();

    using namespace duart;
    const std::vector<devices::Access> expected = {
        write_access(AccessSize::kByte, at(reg::kInterruptMask), 0),
        write_access(AccessSize::kByte, at(reg::kCommandA), kCommandResetReceiver),
        write_access(AccessSize::kByte, at(reg::kCommandA), kCommandResetTransmitter),
        write_access(AccessSize::kByte, at(reg::kCommandA), kCommandResetErrors),
        write_access(AccessSize::kByte, at(reg::kCommandA), kCommandResetModePointer),
        write_access(AccessSize::kByte, at(reg::kModeA), kMode1EightBitsNoParity),
        write_access(AccessSize::kByte, at(reg::kModeA), kMode2OneStopBit),
        write_access(AccessSize::kByte, at(reg::kAuxControl), kAuxBaudSet2),
        write_access(AccessSize::kByte, at(reg::kStatusA), kClock9600Set2),
        write_access(AccessSize::kByte, at(reg::kCommandA), kCommandEnableRx | kCommandEnableTx),
    };
    EXPECT_EQ(recorder.log(), expected);
    EXPECT_EQ(duart_.mode1(), kMode1EightBitsNoParity);
    EXPECT_EQ(duart_.mode2(), kMode2OneStopBit);
    EXPECT_EQ(duart_.clock_select(), kClock9600Set2);
    EXPECT_TRUE(duart_.receiver_enabled());
    EXPECT_TRUE(duart_.transmitter_enabled());
}

TEST_F(DuartConsoleTest, WriteQueuesAndServiceSendsWithNewlinesTranslated) {
    DuartConsole console(bus_, kBase);
    console.init();
    hal::Console& as_hal = console;
    as_hal.write("ok\na\nb", 6);
    EXPECT_EQ(duart_.transmitted(), "");  // nothing goes out from write()
    EXPECT_EQ(as_hal.room(), kConsoleTransmitCapacity - 6);
    as_hal.service();
    EXPECT_EQ(duart_.transmitted(), "ok\r\na\r\nb");
    EXPECT_EQ(as_hal.room(), kConsoleTransmitCapacity);
    EXPECT_EQ(as_hal.dropped(), 0u);
}

TEST_F(DuartConsoleTest, ServiceSendsOnlyWhileTheTransmitterIsReadyAndNeverWaits) {
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    DuartConsole console(recorder, kBase);
    console.init();
    console.write("x\ny", 3);
    duart_.set_transmitter_ready(false);
    recorder.clear();
    console.service();
    ASSERT_EQ(recorder.log().size(), 1u);  // one look at the status register, then back
    EXPECT_EQ(recorder.log()[0].kind, devices::Access::Kind::kRead);
    EXPECT_EQ(recorder.log()[0].address, at(duart::reg::kStatusA));
    EXPECT_EQ(duart_.transmitted(), "");

    duart_.set_transmitter_ready(true);
    recorder.clear();
    console.service();
    ASSERT_GE(recorder.log().size(), 2u);
    EXPECT_EQ(recorder.log()[1], write_access(AccessSize::kByte, at(duart::reg::kDataA), 'x'));
    EXPECT_EQ(duart_.transmitted(), "x\r\ny");
    EXPECT_EQ(console.room(), kConsoleTransmitCapacity);
}

TEST_F(DuartConsoleTest, WhatDoesNotFitIsDroppedAndCounted) {
    DuartConsole console(bus_, kBase);
    console.init();
    const std::string text(kConsoleTransmitCapacity + 10, 'z');
    console.write(text.data(), text.size());
    EXPECT_EQ(console.room(), 0u);
    EXPECT_EQ(console.dropped(), 10u);
    console.service();
    EXPECT_EQ(duart_.transmitted(), text.substr(0, kConsoleTransmitCapacity));
    EXPECT_EQ(console.dropped(), 10u);
}

TEST_F(DuartConsoleTest, WriteNowSendsWhatIsQueuedFirstThenItsOwnText) {
    DuartConsole console(bus_, kBase);
    console.init();
    console.write("queued\n", 7);
    const std::string longer(kConsoleTransmitCapacity * 2, 'w');  // more than the queue
    console.write_now(longer.data(), longer.size());
    console.write_now("\n*** stop\n");
    EXPECT_EQ(duart_.transmitted(), "queued\r\n" + longer + "\r\n*** stop\r\n");
    EXPECT_EQ(console.room(), kConsoleTransmitCapacity);
    EXPECT_EQ(console.dropped(), 0u);
}

TEST_F(DuartConsoleTest, ReadReturnsQueuedCharactersThenNothing) {
    DuartConsole console(bus_, kBase);
    console.init();
    char c = 0;
    EXPECT_FALSE(console.try_get(c));
    duart_.push_input("hi");
    EXPECT_TRUE(console.read_char(c));
    EXPECT_EQ(c, 'h');
    EXPECT_TRUE(console.try_get(c));
    EXPECT_EQ(c, 'i');
    EXPECT_FALSE(console.try_get(c));
    EXPECT_FALSE(bus_.take_bus_error());
}

}  // namespace
}  // namespace mitpar::board::iv3201a

#include "host_sim/devices/model_bus.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "board/common/bus.hpp"
#include "host_sim/devices/recording_bus.hpp"
#include "tests/host_sim/devices/probe_model.hpp"

namespace mitpar::devices {
namespace {

static_assert(board::Bus<ModelBus>);
static_assert(board::Bus<RecordingBus<ModelBus>>);

TEST(ModelBus, DecodesAnAddressToItsModelAtTheOffset) {
    ModelBus bus;
    ProbeModel low;
    ProbeModel high;
    bus.map(0x1000, 0x100, low);
    bus.map(0xFFFF8000, 0x8000, high);

    EXPECT_EQ(bus.read16(0x1022), 0x1022);
    EXPECT_EQ(low.last_offset, 0x22u);
    EXPECT_EQ(low.last_size, AccessSize::kWord);
    bus.write32(0xFFFFFFFC, 0xCAFEF00D);
    EXPECT_EQ(high.last_offset, 0x7FFCu);
    EXPECT_EQ(high.last_value, 0xCAFEF00Du);
    EXPECT_FALSE(bus.take_bus_error());
}

TEST(ModelBus, UnmappedAccessIsABusErrorFlaggedOnceAndCounted) {
    ModelBus bus;
    ProbeModel model;
    FaultLog log;
    bus.map(0x1000, 0x10, model);
    bus.set_fault_listener(&log);

    EXPECT_EQ(bus.read8(0x2000), 0xFF);  // open bus
    bus.write16(0x100F, 0x1234);         // straddles the end of the window
    EXPECT_TRUE(bus.take_bus_error());
    EXPECT_FALSE(bus.take_bus_error());
    EXPECT_EQ(bus.bus_error_count(), 2u);
    ASSERT_EQ(log.faults.size(), 2u);
    EXPECT_EQ(log.faults[0].address, 0x2000u);
    EXPECT_FALSE(log.faults[0].write);
    EXPECT_EQ(log.faults[1].address, 0x100Fu);
    EXPECT_TRUE(log.faults[1].write);
    EXPECT_EQ(log.faults[1].size, AccessSize::kWord);
}

TEST(ModelBus, RefusesOverlappingOrEmptyWindows) {
    ModelBus bus;
    ProbeModel a;
    ProbeModel b;
    bus.map(0x1000, 0x100, a);
    EXPECT_THROW(bus.map(0x10FF, 0x10, b), std::invalid_argument);
    EXPECT_THROW(bus.map(0x0F00, 0x101, b), std::invalid_argument);
    EXPECT_THROW(bus.map(0x3000, 0, b), std::invalid_argument);
    EXPECT_THROW(bus.map(0xFFFFFFF0, 0x20, b), std::invalid_argument);
    EXPECT_NO_THROW(bus.map(0x1100, 0x10, b));
}

TEST(ModelBus, TimePassesOnlyWhenAdvancedOrPerAccessWhenAsked) {
    ModelBus bus;
    ProbeModel a;
    ProbeModel b;
    bus.map(0x0, 0x10, a);
    bus.map(0x10, 0x10, b);
    bus.read8(0x0);
    EXPECT_EQ(a.ticks_seen, 0u);
    bus.advance(5);
    EXPECT_EQ(a.ticks_seen, 5u);
    EXPECT_EQ(b.ticks_seen, 5u);
    bus.set_ticks_per_access(3);
    bus.read8(0x0);
    bus.write8(0x40, 1);  // a faulting access is still a bus cycle
    EXPECT_EQ(a.ticks_seen, 11u);
    EXPECT_EQ(b.ticks_seen, 11u);
}

TEST(RecordingBus, LogsEveryAccessInOrderWithTheValueSeen) {
    ModelBus inner;
    ProbeModel model;
    inner.map(0x100, 0x100, model);
    RecordingBus<ModelBus> bus(inner);

    bus.write8(0x101, 0x5A);
    const auto word = bus.read16(0x110);
    bus.write32(0x120, 0x01020304);
    const std::vector<Access> expected = {
        write_access(AccessSize::kByte, 0x101, 0x5A),
        read_access(AccessSize::kWord, 0x110, word),
        write_access(AccessSize::kLong, 0x120, 0x01020304),
    };
    EXPECT_EQ(bus.log(), expected);
    EXPECT_EQ(word, 0x1010);
    bus.read8(0x0);
    EXPECT_TRUE(bus.take_bus_error());
}

}  // namespace
}  // namespace mitpar::devices

#include "host_sim/devices/window_bus.hpp"

#include <gtest/gtest.h>

#include "board/common/bus.hpp"
#include "tests/host_sim/devices/probe_model.hpp"

namespace mitpar::devices {
namespace {

static_assert(board::Bus<WindowBus<ProbeModel>>);

struct TwoDevices {
    TwoDevices() {
        bus.map(0x1000, 0x40, own);
        bus.map(0x2000, 0x40, other);
        bus.set_fault_listener(&log);
    }
    ModelBus bus;
    ProbeModel own;
    ProbeModel other;
    FaultLog log;
};

TEST(WindowBus, ReachesItsOwnModelAtTheOffsetTheFullBusWouldGive) {
    TwoDevices cage;
    WindowBus<ProbeModel> bus(cage.bus, 0x1000, 0x40, cage.own);
    ASSERT_TRUE(bus.maps_the_same());

    EXPECT_EQ(bus.read8(0x1011), 0x11);  // the probe answers 0x1000 + offset, a byte of it
    EXPECT_EQ(cage.own.last_size, AccessSize::kByte);
    EXPECT_EQ(bus.read16(0x1022), 0x1022);
    EXPECT_EQ(cage.own.last_size, AccessSize::kWord);
    bus.write32(0x103C, 0xCAFEF00D);  // the last long word of the window
    EXPECT_EQ(cage.own.last_offset, 0x3Cu);
    EXPECT_EQ(cage.own.last_value, 0xCAFEF00Du);
    EXPECT_EQ(cage.own.accesses, 3u);
    EXPECT_FALSE(bus.take_bus_error());
}

TEST(WindowBus, AnyOtherAddressGoesThroughTheFullBus) {
    TwoDevices cage;
    WindowBus<ProbeModel> bus(cage.bus, 0x1000, 0x40, cage.own);

    EXPECT_EQ(bus.read8(0x2005), 0x05);  // the other device answers at its offset
    EXPECT_EQ(cage.other.last_offset, 0x5u);
    bus.write8(0x2006, 0x77);
    EXPECT_EQ(cage.other.last_value, 0x77u);
    EXPECT_EQ(cage.own.accesses, 0u);
    EXPECT_FALSE(bus.take_bus_error());

    EXPECT_EQ(bus.read8(0x0FFF), 0xFF);  // just below the window: nobody answers
    bus.write32(0x103E, 1);              // straddles the window's end
    EXPECT_TRUE(bus.take_bus_error());
    EXPECT_FALSE(cage.bus.take_bus_error());  // one flag, the full bus's
    ASSERT_EQ(cage.log.faults.size(), 2u);
    EXPECT_EQ(cage.log.faults[0].address, 0x0FFFu);
    EXPECT_EQ(cage.log.faults[1].address, 0x103Eu);
    EXPECT_TRUE(cage.log.faults[1].write);
    EXPECT_EQ(cage.own.accesses, 0u);
}

TEST(WindowBus, SaysWhenItsWindowIsNotTheMappedOne) {
    TwoDevices cage;
    EXPECT_TRUE(WindowBus<ProbeModel>(cage.bus, 0x2000, 0x40, cage.other).maps_the_same());
    EXPECT_FALSE(WindowBus<ProbeModel>(cage.bus, 0x2000, 0x40, cage.own).maps_the_same());
    EXPECT_FALSE(WindowBus<ProbeModel>(cage.bus, 0x2000, 0x20, cage.other).maps_the_same());
    EXPECT_FALSE(WindowBus<ProbeModel>(cage.bus, 0x2010, 0x30, cage.other).maps_the_same());
    EXPECT_FALSE(WindowBus<ProbeModel>(cage.bus, 0x3000, 0x40, cage.other).maps_the_same());
}

TEST(WindowBus, AnAccessTakesTheFullBussShareOfModelTime) {
    TwoDevices cage;
    WindowBus<ProbeModel> bus(cage.bus, 0x1000, 0x40, cage.own);
    cage.bus.set_ticks_per_access(3);
    bus.read8(0x1000);
    bus.write8(0x2000, 1);
    bus.read8(0x5000);  // a faulting access is still a bus cycle
    EXPECT_EQ(cage.own.ticks_seen, 9u);
    EXPECT_EQ(cage.other.ticks_seen, 9u);
}

}  // namespace
}  // namespace mitpar::devices

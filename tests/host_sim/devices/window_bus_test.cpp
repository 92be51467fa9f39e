#include "host_sim/devices/window_bus.hpp"

#include <gtest/gtest.h>

#include "board/common/bus.hpp"
#include "board/common/byte_registers.hpp"
#include "host_sim/devices/byte_register_model.hpp"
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

// A window takes no model time, so it is not the same as a bus that times its accesses.
TEST(WindowBus, IsNotTheSameOnABusThatTimesItsAccesses) {
    TwoDevices cage;
    WindowBus<ProbeModel> bus(cage.bus, 0x1000, 0x40, cage.own);
    ASSERT_TRUE(bus.maps_the_same());
    cage.bus.set_ticks_per_access(3);
    EXPECT_FALSE(bus.maps_the_same());
    bus.read8(0x2000);  // the other device, through the full bus: timed as ever
    EXPECT_EQ(cage.other.ticks_seen, 3u);
}

constexpr board::ByteLane kOddLane{2, 1};

// An 8-bit device on the odd lane: register n answers 0x40 + n, writes are logged.
class LaneProbe final : public ByteRegisterModel<LaneProbe, kOddLane> {
  public:
    ~LaneProbe() override = default;
    unsigned reads = 0;
    unsigned last_written = 0;
    std::uint8_t last_value = 0;

  private:
    friend ByteRegisterModel;
    std::uint8_t read_register(unsigned reg) {
        ++reads;
        return static_cast<std::uint8_t>(0x40 + reg);
    }
    void write_register(unsigned reg, std::uint8_t value) {
        last_written = reg;
        last_value = value;
    }
};

// Registers by number reach the register the address decodes to, and anything the
// address path would not give to this device (another lane, base or window) goes that way.
TEST(WindowBus, ARegisterByNumberIsTheRegisterItsAddressDecodesTo) {
    ModelBus full;
    LaneProbe lanes;
    ProbeModel other;
    full.map(0x1000, 0x20, lanes);  // registers 0-15
    full.map(0x2000, 0x20, other);
    WindowBus<LaneProbe> bus(full, 0x1000, 0x20, lanes);
    ASSERT_TRUE(bus.maps_the_same());

    board::ByteRegisters<WindowBus<LaneProbe>, kOddLane> by_number(bus, 0x1000);
    board::ByteRegisters<ModelBus, kOddLane> by_address(full, 0x1000);
    for (unsigned reg = 0; reg < 18; ++reg) {  // 16 and 17 are past the window
        const std::uint8_t numbered = by_number.get(reg);
        const bool numbered_error = bus.take_bus_error();
        const std::uint8_t addressed = by_address.get(reg);
        const bool addressed_error = full.take_bus_error();
        EXPECT_EQ(numbered, addressed) << reg;
        EXPECT_EQ(numbered_error, addressed_error) << reg;
        EXPECT_EQ(numbered_error, reg >= 16) << reg;
    }
    EXPECT_EQ(lanes.reads, 2u * 16u);
    by_number.set(5, 0x99);
    EXPECT_EQ(lanes.last_written, 5u);
    EXPECT_EQ(lanes.last_value, 0x99);

    board::ByteRegisters<WindowBus<LaneProbe>, board::ByteLane{2, 0}> even_lane(bus, 0x1000);
    EXPECT_EQ(even_lane.get(3), 0xFF);  // an even byte: no register of this device
    board::ByteRegisters<WindowBus<LaneProbe>, kOddLane> elsewhere(bus, 0x2000);
    EXPECT_EQ(elsewhere.get(2), 0x05);  // the other device, at offset 5
    EXPECT_EQ(lanes.reads, 2u * 16u);
}

}  // namespace
}  // namespace mitpar::devices

// The Bus concept's sized accesses (board/common/bus.hpp) in terms of one read and one
// write that take the access size: how every host bus answers the drivers. Inline, as
// every driver access comes through them.
#pragma once

#include <cstdint>

#include "host_sim/devices/device_model.hpp"

namespace mitpar::devices {

template <class Bus>
class SizedAccess {
  public:
    std::uint8_t read8(std::uint32_t address) {
        return static_cast<std::uint8_t>(bus().read(address, AccessSize::kByte));
    }
    std::uint16_t read16(std::uint32_t address) {
        return static_cast<std::uint16_t>(bus().read(address, AccessSize::kWord));
    }
    std::uint32_t read32(std::uint32_t address) { return bus().read(address, AccessSize::kLong); }
    void write8(std::uint32_t address, std::uint8_t value) {
        bus().write(address, AccessSize::kByte, value);
    }
    void write16(std::uint32_t address, std::uint16_t value) {
        bus().write(address, AccessSize::kWord, value);
    }
    void write32(std::uint32_t address, std::uint32_t value) {
        bus().write(address, AccessSize::kLong, value);
    }

  private:
    Bus& bus() { return static_cast<Bus&>(*this); }
};

}  // namespace mitpar::devices

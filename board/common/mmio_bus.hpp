// Register access for drivers on the real boards: plain volatile loads and stores.
//
// Every board driver is a template on its Bus so that the same driver code runs on
// the boards (MmioBus) and on the host against register-level device models
// (host_sim/devices), with no virtual call on the servo tick path. A Bus provides
// read8/read16/read32 and write8/write16/write32 on 32-bit bus addresses, and
// take_bus_error() (board/common/bus.hpp states the whole concept).
#pragma once

#include <cstdint>

namespace mitpar::board {

struct MmioBus {
    static std::uint8_t read8(std::uint32_t address) { return *pointer<std::uint8_t>(address); }
    static std::uint16_t read16(std::uint32_t address) { return *pointer<std::uint16_t>(address); }
    static std::uint32_t read32(std::uint32_t address) { return *pointer<std::uint32_t>(address); }
    static void write8(std::uint32_t address, std::uint8_t value) {
        *pointer<std::uint8_t>(address) = value;
    }
    static void write16(std::uint32_t address, std::uint16_t value) {
        *pointer<std::uint16_t>(address) = value;
    }
    static void write32(std::uint32_t address, std::uint32_t value) {
        *pointer<std::uint32_t>(address) = value;
    }
    // On the boards a VMEbus time-out (IV-3273 bus timer) is a bus-error exception
    // (vector 2), not a value: the access never completes normally, so a driver never
    // sees one here. The IV-3273 status registers tell afterwards which cycle failed.
    static constexpr bool take_bus_error() { return false; }

  private:
    template <typename T>
    static volatile T* pointer(std::uint32_t address) {
        return reinterpret_cast<volatile T*>(static_cast<std::uintptr_t>(address));
    }
};

}  // namespace mitpar::board

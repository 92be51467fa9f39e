// The Bus concept every board driver is written against (MmioBus on the boards, the
// device-model bus on the host), and the status a bus error maps to.
#pragma once

#include <concepts>
#include <cstdint>

#include "hal/status.hpp"

namespace mitpar::board {

template <typename B>
concept Bus = requires(B& bus, std::uint32_t address, std::uint8_t v8, std::uint16_t v16,
                       std::uint32_t v32) {
    { bus.read8(address) } -> std::same_as<std::uint8_t>;
    { bus.read16(address) } -> std::same_as<std::uint16_t>;
    { bus.read32(address) } -> std::same_as<std::uint32_t>;
    bus.write8(address, v8);
    bus.write16(address, v16);
    bus.write32(address, v32);
    // True once after an access failed (no device answered); clears the flag.
    { bus.take_bus_error() } -> std::same_as<bool>;
};

// kBusError if an access since the last check failed, else kOk.
template <Bus B>
hal::Status bus_status(B& bus) {
    return bus.take_bus_error() ? hal::Status::kBusError : hal::Status::kOk;
}

}  // namespace mitpar::board

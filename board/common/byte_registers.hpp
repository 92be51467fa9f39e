// The registers of one 8-bit peripheral on a byte lane (board/common/byte_lane.hpp),
// read and written through a driver's Bus. The lane is a template argument: a register's
// address is then the base plus a constant. A bus that can take a register by number
// (the host's WindowBus: read_register8 / write_register8) gets it so, and skips
// decoding the address again; the boards' bus takes the address.
#pragma once

#include <cstdint>

#include "board/common/bus.hpp"
#include "board/common/byte_lane.hpp"

namespace mitpar::board {

template <Bus B, ByteLane kLane>
class ByteRegisters {
  public:
    constexpr ByteRegisters(B& bus, std::uint32_t base) : bus_(bus), base_(base) {}

    std::uint32_t address(unsigned reg) const { return base_ + kLane.offset_of(reg); }
    std::uint8_t get(unsigned reg) const {
        if constexpr (requires { bus_.template read_register8<kLane>(base_, reg); }) {
            return bus_.template read_register8<kLane>(base_, reg);
        } else {
            return bus_.read8(address(reg));
        }
    }
    void set(unsigned reg, std::uint8_t value) const {
        if constexpr (requires { bus_.template write_register8<kLane>(base_, reg, value); }) {
            bus_.template write_register8<kLane>(base_, reg, value);
        } else {
            bus_.write8(address(reg), value);
        }
    }
    B& bus() const { return bus_; }

  private:
    B& bus_;
    std::uint32_t base_;
};

}  // namespace mitpar::board

// The registers of one 8-bit peripheral on a byte lane (board/common/byte_lane.hpp),
// read and written through a driver's Bus. The lane is a template argument: a register's
// address is then the base plus a constant.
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
    std::uint8_t get(unsigned reg) const { return bus_.read8(address(reg)); }
    void set(unsigned reg, std::uint8_t value) const { bus_.write8(address(reg), value); }
    B& bus() const { return bus_; }

  private:
    B& bus_;
    std::uint32_t base_;
};

}  // namespace mitpar::board

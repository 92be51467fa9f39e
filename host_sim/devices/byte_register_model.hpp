// Base for models of 8-bit peripherals on one byte lane (board/common/byte_lane.hpp):
// decodes the bus offset to a register number. A wider access carries the register
// in its lane's byte (big-endian) and floats the other bytes (0xFF).
//
// The model's own registers (Device::read_register / write_register, private, with this
// base a friend) are called directly, not through a second virtual call: every driver
// access of the simulation comes through here. The lane is a template argument, so the
// decode folds to a mask and a shift.
#pragma once

#include <cstdint>

#include "board/common/byte_lane.hpp"
#include "host_sim/devices/device_model.hpp"

namespace mitpar::devices {

template <class Device, board::ByteLane kLane>
class ByteRegisterModel : public DeviceModel {
  public:
    static constexpr board::ByteLane lane = kLane;

    // Register `reg` by number, as a byte access at kLane.offset_of(reg) decodes to it.
    std::uint8_t read_byte_register(unsigned reg) { return device().read_register(reg); }
    void write_byte_register(unsigned reg, std::uint8_t value) {
        device().write_register(reg, value);
    }

    // Byte accesses (what the drivers make) inline; the wider ones out of line, so the
    // byte path stays a leaf without the loop's registers to save.
    std::uint32_t read(std::uint32_t offset, AccessSize size) final {
        if (size != AccessSize::kByte) [[unlikely]] {
            return read_wide(offset, size);
        }
        unsigned reg = 0;
        return decode(offset, reg) ? device().read_register(reg) : 0xFF;
    }
    void write(std::uint32_t offset, AccessSize size, std::uint32_t value) final {
        if (size != AccessSize::kByte) [[unlikely]] {
            write_wide(offset, size, value);
            return;
        }
        unsigned reg = 0;
        if (decode(offset, reg)) {
            device().write_register(reg, static_cast<std::uint8_t>(value));
        }
    }

  private:
    Device& device() { return static_cast<Device&>(*this); }
    [[gnu::noinline]] void write_wide(std::uint32_t offset, AccessSize size, std::uint32_t value) {
        const auto bytes = static_cast<unsigned>(size);
        for (unsigned i = 0; i < bytes; ++i) {
            unsigned reg = 0;
            if (decode(offset + i, reg)) {
                device().write_register(reg,
                                        static_cast<std::uint8_t>(value >> (8 * (bytes - 1 - i))));
            }
        }
    }
    [[gnu::noinline]] std::uint32_t read_wide(std::uint32_t offset, AccessSize size) {
        const auto bytes = static_cast<unsigned>(size);
        std::uint32_t value = 0;
        for (unsigned i = 0; i < bytes; ++i) {
            unsigned reg = 0;
            const std::uint8_t byte = decode(offset + i, reg) ? device().read_register(reg) : 0xFF;
            value = value << 8 | byte;
        }
        return value;
    }
    static bool decode(std::uint32_t offset, unsigned& reg) { return kLane.decode(offset, reg); }
};

}  // namespace mitpar::devices

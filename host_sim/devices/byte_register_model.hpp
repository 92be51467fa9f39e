// Base for models of 8-bit peripherals on one byte lane (board/common/byte_lane.hpp):
// decodes the bus offset to a register number. A wider access carries the register
// in its lane's byte (big-endian) and floats the other bytes (0xFF).
#pragma once

#include <cstdint>

#include "board/common/byte_lane.hpp"
#include "host_sim/devices/device_model.hpp"

namespace mitpar::devices {

class ByteRegisterModel : public DeviceModel {
  public:
    explicit ByteRegisterModel(board::ByteLane lane);

    // Inline for the byte access every driver here makes; wider ones go a register at a
    // time out of line.
    std::uint32_t read(std::uint32_t offset, AccessSize size) final {
        unsigned reg = 0;
        if (size != AccessSize::kByte) {
            return read_wide(offset, size);
        }
        return decode(offset, reg) ? read_register(reg) : 0xFF;
    }
    void write(std::uint32_t offset, AccessSize size, std::uint32_t value) final {
        unsigned reg = 0;
        if (size != AccessSize::kByte) {
            write_wide(offset, size, value);
        } else if (decode(offset, reg)) {
            write_register(reg, static_cast<std::uint8_t>(value));
        }
    }

  protected:
    virtual std::uint8_t read_register(unsigned reg) = 0;
    virtual void write_register(unsigned reg, std::uint8_t value) = 0;

  private:
    std::uint32_t read_wide(std::uint32_t offset, AccessSize size);
    void write_wide(std::uint32_t offset, AccessSize size, std::uint32_t value);
    bool decode(std::uint32_t offset, unsigned& reg) const {
        if (stride_shift_ < 0) {
            return lane_.decode(offset, reg);
        }
        // A power-of-two stride (every board here): the lane's decode without a division.
        const std::uint32_t on_lane = offset - lane_.lane;
        if (offset < lane_.lane || (on_lane & (lane_.stride - 1)) != 0) {
            return false;
        }
        reg = static_cast<unsigned>(on_lane >> stride_shift_);
        return true;
    }

    board::ByteLane lane_;
    int stride_shift_;  // log2 of the stride, or -1 if it is no power of two
};

}  // namespace mitpar::devices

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
    explicit ByteRegisterModel(board::ByteLane lane) : lane_(lane) {}

    std::uint32_t read(std::uint32_t offset, AccessSize size) final;
    void write(std::uint32_t offset, AccessSize size, std::uint32_t value) final;

  protected:
    virtual std::uint8_t read_register(unsigned reg) = 0;
    virtual void write_register(unsigned reg, std::uint8_t value) = 0;

  private:
    board::ByteLane lane_;
};

}  // namespace mitpar::devices

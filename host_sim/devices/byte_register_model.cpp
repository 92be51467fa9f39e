#include "host_sim/devices/byte_register_model.hpp"

#include <bit>

namespace mitpar::devices {

ByteRegisterModel::ByteRegisterModel(board::ByteLane lane)
    : lane_(lane),
      stride_shift_(std::has_single_bit(lane.stride) ? std::countr_zero(lane.stride) : -1) {}

std::uint32_t ByteRegisterModel::read_wide(std::uint32_t offset, AccessSize size) {
    unsigned reg = 0;
    const auto bytes = static_cast<unsigned>(size);
    std::uint32_t value = 0;
    for (unsigned i = 0; i < bytes; ++i) {
        const std::uint8_t byte = decode(offset + i, reg) ? read_register(reg) : 0xFF;
        value = value << 8 | byte;
    }
    return value;
}

void ByteRegisterModel::write_wide(std::uint32_t offset, AccessSize size, std::uint32_t value) {
    const auto bytes = static_cast<unsigned>(size);
    for (unsigned i = 0; i < bytes; ++i) {
        unsigned reg = 0;
        if (decode(offset + i, reg)) {
            write_register(reg, static_cast<std::uint8_t>(value >> (8 * (bytes - 1 - i))));
        }
    }
}

}  // namespace mitpar::devices

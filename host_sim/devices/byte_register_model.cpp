#include "host_sim/devices/byte_register_model.hpp"

namespace mitpar::devices {

std::uint32_t ByteRegisterModel::read(std::uint32_t offset, AccessSize size) {
    const auto bytes = static_cast<unsigned>(size);
    std::uint32_t value = 0;
    for (unsigned i = 0; i < bytes; ++i) {
        unsigned reg = 0;
        const std::uint8_t byte = lane_.decode(offset + i, reg) ? read_register(reg) : 0xFF;
        value = value << 8 | byte;
    }
    return value;
}

void ByteRegisterModel::write(std::uint32_t offset, AccessSize size, std::uint32_t value) {
    const auto bytes = static_cast<unsigned>(size);
    for (unsigned i = 0; i < bytes; ++i) {
        unsigned reg = 0;
        if (lane_.decode(offset + i, reg)) {
            write_register(reg, static_cast<std::uint8_t>(value >> (8 * (bytes - 1 - i))));
        }
    }
}

}  // namespace mitpar::devices

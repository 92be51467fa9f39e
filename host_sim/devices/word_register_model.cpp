#include "host_sim/devices/word_register_model.hpp"

namespace mitpar::devices {

std::uint32_t WordRegisterModel::read(std::uint32_t offset, AccessSize size) {
    switch (size) {
        case AccessSize::kByte: {
            const std::uint16_t word = read_word(offset & ~1U);
            return (offset & 1U) != 0 ? word & 0xFFU : word >> 8;
        }
        case AccessSize::kWord:
            return read_word(offset & ~1U);
        case AccessSize::kLong: {
            const std::uint32_t high = read_word(offset & ~1U);
            return high << 16 | read_word((offset & ~1U) + 2);
        }
    }
    return 0xFFFFFFFF;
}

void WordRegisterModel::write(std::uint32_t offset, AccessSize size, std::uint32_t value) {
    if (size == AccessSize::kWord) {
        write_word(offset & ~1U, static_cast<std::uint16_t>(value));
    } else if (size == AccessSize::kLong) {
        write_word(offset & ~1U, static_cast<std::uint16_t>(value >> 16));
        write_word((offset & ~1U) + 2, static_cast<std::uint16_t>(value));
    }
}

}  // namespace mitpar::devices

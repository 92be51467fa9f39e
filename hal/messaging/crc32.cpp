#include "hal/messaging/crc32.hpp"

#include <array>

namespace mitpar::hal::messaging {
namespace {

constexpr std::uint32_t kPolynomial = 0xEDB88320u;

// 1 KiB in ROM/data, built at compile time: no start-up work, no static constructor.
constexpr std::array<std::uint32_t, 256> make_table() {
    std::array<std::uint32_t, 256> table{};
    for (std::uint32_t i = 0; i < 256; ++i) {
        std::uint32_t crc = i;
        for (int bit = 0; bit < 8; ++bit) {
            crc = (crc & 1u) != 0 ? (crc >> 1) ^ kPolynomial : crc >> 1;
        }
        table[i] = crc;
    }
    return table;
}

constexpr std::array<std::uint32_t, 256> kTable = make_table();

}  // namespace

void Crc32::add_byte(std::uint8_t byte) {
    state_ = (state_ >> 8) ^ kTable[(state_ ^ byte) & 0xFFu];
}

void Crc32::add_bytes(const std::uint8_t* bytes, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) {
        add_byte(bytes[i]);
    }
}

void Crc32::add_word(std::uint32_t word) {
    add_byte(static_cast<std::uint8_t>(word >> 24));
    add_byte(static_cast<std::uint8_t>(word >> 16));
    add_byte(static_cast<std::uint8_t>(word >> 8));
    add_byte(static_cast<std::uint8_t>(word));
}

void Crc32::add_words(const std::uint32_t* words, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) {
        add_word(words[i]);
    }
}

std::uint32_t crc32_bytes(const std::uint8_t* bytes, std::size_t count) {
    Crc32 crc;
    crc.add_bytes(bytes, count);
    return crc.value();
}

std::uint32_t crc32_words(const std::uint32_t* words, std::size_t count) {
    Crc32 crc;
    crc.add_words(words, count);
    return crc.value();
}

}  // namespace mitpar::hal::messaging

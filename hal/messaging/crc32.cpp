#include "hal/messaging/crc32.hpp"

#include <array>

namespace mitpar::hal::messaging {
namespace {

constexpr std::uint32_t kPolynomial = 0xEDB88320u;

// Built at compile time: no start-up work, no static constructor. kTables[0] is the
// byte table; kTables[k] advances a byte k more positions, so a whole word takes four
// independent look-ups instead of four dependent ones (4 KiB in ROM/data).
using Table = std::array<std::uint32_t, 256>;

constexpr std::array<Table, 4> make_tables() {
    std::array<Table, 4> tables{};
    for (std::uint32_t i = 0; i < 256; ++i) {
        std::uint32_t crc = i;
        for (int bit = 0; bit < 8; ++bit) {
            crc = (crc & 1u) != 0 ? (crc >> 1) ^ kPolynomial : crc >> 1;
        }
        tables[0][i] = crc;
    }
    for (std::size_t k = 1; k < tables.size(); ++k) {
        for (std::uint32_t i = 0; i < 256; ++i) {
            const std::uint32_t previous = tables[k - 1][i];
            tables[k][i] = (previous >> 8) ^ tables[0][previous & 0xFFu];
        }
    }
    return tables;
}

constexpr std::array<Table, 4> kTables = make_tables();
constexpr const Table& kTable = kTables[0];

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
    // The four bytes, most significant first, as add_byte would take them in turn.
    const std::uint32_t x = state_ ^ ((word >> 24) | ((word >> 8) & 0xFF00u) |
                                      ((word << 8) & 0xFF0000u) | (word << 24));
    state_ = kTables[3][x & 0xFFu] ^ kTables[2][(x >> 8) & 0xFFu] ^ kTables[1][(x >> 16) & 0xFFu] ^
             kTables[0][x >> 24];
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

#include "hal/messaging/crc32.hpp"

#include <array>

namespace mitpar::hal::messaging {
namespace {

constexpr std::uint32_t kPolynomial = 0xEDB88320u;

// Built at compile time: no start-up work, no static constructor. kByteTable takes one
// byte. kWordTables take a whole word in four independent look-ups instead of four
// dependent ones: kWordTables[k] advances a byte k more positions, and its entries are
// byte-swapped, so the loop keeps the state byte-swapped and XORs each word in as it is,
// most significant byte first, with no swap per word (4 KiB in ROM/data).
using Table = std::array<std::uint32_t, 256>;

[[gnu::always_inline]] constexpr std::uint32_t byte_swapped(std::uint32_t v) {
    return (v >> 24) | ((v >> 8) & 0xFF00u) | ((v << 8) & 0xFF0000u) | (v << 24);
}

constexpr Table make_byte_table() {
    Table table{};
    for (std::uint32_t i = 0; i < 256; ++i) {
        std::uint32_t crc = i;
        for (int bit = 0; bit < 8; ++bit) {
            crc = (crc & 1u) != 0 ? (crc >> 1) ^ kPolynomial : crc >> 1;
        }
        table[i] = crc;
    }
    return table;
}

constexpr Table kByteTable = make_byte_table();

constexpr std::array<Table, 4> make_word_tables() {
    std::array<Table, 4> tables{};
    tables[0] = kByteTable;
    for (std::size_t k = 1; k < tables.size(); ++k) {
        for (std::uint32_t i = 0; i < 256; ++i) {
            const std::uint32_t previous = tables[k - 1][i];
            tables[k][i] = (previous >> 8) ^ kByteTable[previous & 0xFFu];
        }
    }
    for (Table& table : tables) {
        for (std::uint32_t& entry : table) {
            entry = byte_swapped(entry);
        }
    }
    return tables;
}

constexpr std::array<Table, 4> kWordTables = make_word_tables();

}  // namespace

void Crc32::add_byte(std::uint8_t byte) {
    state_ = (state_ >> 8) ^ kByteTable[(state_ ^ byte) & 0xFFu];
}

void Crc32::add_bytes(const std::uint8_t* bytes, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) {
        add_byte(bytes[i]);
    }
}

namespace {

// One word into a byte-swapped state: its low byte meets the word's most significant
// byte, as add_byte would take the four bytes in turn. A byte at a time off the bottom
// (shift, mask, look up): on the 68020 cheaper than extracting each byte in place.
[[gnu::always_inline]] inline std::uint32_t add_to_swapped(std::uint32_t swapped,
                                                           std::uint32_t word) {
    std::uint32_t x = swapped ^ word;
    std::uint32_t next = kWordTables[0][x & 0xFFu];
    x >>= 8;
    next ^= kWordTables[1][x & 0xFFu];
    x >>= 8;
    next ^= kWordTables[2][x & 0xFFu];
    x >>= 8;
    return next ^ kWordTables[3][x];
}

}  // namespace

void Crc32::add_word(std::uint32_t word) {
    state_ = byte_swapped(add_to_swapped(byte_swapped(state_), word));
}

void Crc32::add_words(const std::uint32_t* words, std::size_t count) {
    std::uint32_t swapped = byte_swapped(state_);
    for (std::size_t i = 0; i < count; ++i) {
        swapped = add_to_swapped(swapped, words[i]);
    }
    state_ = byte_swapped(swapped);
}

void Crc32::add_words(std::uint32_t first, std::uint32_t second, const std::uint32_t* words,
                      std::size_t count) {
    std::uint32_t swapped = add_to_swapped(add_to_swapped(byte_swapped(state_), first), second);
    for (std::size_t i = 0; i < count; ++i) {
        swapped = add_to_swapped(swapped, words[i]);
    }
    state_ = byte_swapped(swapped);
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

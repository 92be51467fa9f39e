// 12-bit converter codes as the DT boards present them (DT28xx style: offset binary
// for bipolar ranges, two's complement by jumper) and the signed counts the HAL uses.
#pragma once

#include <cstdint>

namespace mitpar::board {

enum class ConverterCoding : std::uint8_t { kOffsetBinary, kTwosComplement };

inline constexpr std::int16_t kCounts12Min = -2048;
inline constexpr std::int16_t kCounts12Max = 2047;

constexpr std::int16_t to_signed12(std::uint16_t raw, ConverterCoding coding) {
    const int code = raw & 0x0FFF;
    if (coding == ConverterCoding::kOffsetBinary) {
        return static_cast<std::int16_t>(code - 2048);
    }
    return static_cast<std::int16_t>(code >= 2048 ? code - 4096 : code);
}

// counts must already be in [kCounts12Min, kCounts12Max].
constexpr std::uint16_t from_signed12(std::int16_t counts, ConverterCoding coding) {
    if (coding == ConverterCoding::kOffsetBinary) {
        return static_cast<std::uint16_t>(counts + 2048);
    }
    return static_cast<std::uint16_t>(counts & 0x0FFF);
}

constexpr bool fits_signed12(std::int16_t counts) {
    return counts >= kCounts12Min && counts <= kCounts12Max;
}

}  // namespace mitpar::board

// Board facts for the Data Translation DT1406 (8-channel 12-bit DAC, the servo's
// amplifier commands).
//
// No DT1406 manual was found in public sources. Modelled on the same vendor's DT2815
// (8-channel 12-bit DAC, Linux comedi dt2815.c) for channels and coding, presented as
// a VME A16/D16 slave with one data register per channel, written directly (as VMIC's
// documented VMIVME-4132 analog output board takes its channels). Check against the real
// manual; only this file changes.
#pragma once

#include <cstdint>

#include "board/common/converter_coding.hpp"
#include "board/common/vme.hpp"

namespace mitpar::board::dt1406 {

inline constexpr std::uint32_t kA16Address = 0x8100;  // jumpered
inline constexpr std::uint8_t kAddressModifier = vme::kAmA16Supervisor;
inline constexpr std::uint32_t kWindowSize = 0x20;

namespace reg {
inline constexpr std::uint32_t kDac0 = 0x00;  // DAC n at kDac0 + 2n, 16-bit, 12 bits used
}

inline constexpr unsigned kChannels = 8;
inline constexpr ConverterCoding kCoding = ConverterCoding::kOffsetBinary;
inline constexpr float kMinVolts = -10.0F;
inline constexpr float kMaxVolts = 10.0F;
inline constexpr unsigned kBits = 12;

struct Config {
    std::uint32_t base;  // as the CPU addresses the board
};

}  // namespace mitpar::board::dt1406

#pragma once
// The JR3 data as the force/IO image reads it from the MVME340 parallel port. The 1988
// parallel format is not documented (boards-research.md §5.2 [NF]), so this is the project's
// own framing of what is known: six raw (coupled) channels Fx Fy Fz Mx My Mz as 15-bit two's
// complement counts, ±16384 = full scale (the JR3 convention), sent as 16-bit words:
//   word 0      header:  bit 15 = 1, bit 14 = 0, bits 11..0 sequence number
//   words 1..6  data:    bit 15 = 0, bits 14..0 the count
//   word 7      trailer: bits 15..14 = 11, bits 13..6 checksum (low byte of the sum of the
//               six data words), bits 5..0 saturation flags (bit i = channel i)
// Bit 15 tells frame words from data words, so a reader that lost sync finds it again.

#include <array>
#include <cstdint>

namespace mitpar::plant {

inline constexpr int kJr3Channels = 6;
inline constexpr int kJr3FrameWords = 8;
inline constexpr std::int32_t kJr3CountMin = -16384;  // 15-bit range
inline constexpr std::int32_t kJr3CountMax = 16383;
inline constexpr double kJr3CountsFullScale = 16384.0;

struct Jr3Frame {
    std::uint16_t sequence = 0;  // 12 bits used
    std::array<std::int16_t, kJr3Channels> counts{};
    std::uint8_t saturated = 0;  // bit i: channel i hit its 15-bit limit
};

enum class Jr3ParseError { kOk, kBadHeader, kBadData, kBadTrailer, kBadChecksum };

std::array<std::uint16_t, kJr3FrameWords> serialise(const Jr3Frame& frame);
Jr3ParseError parse(const std::array<std::uint16_t, kJr3FrameWords>& words, Jr3Frame& out);

}  // namespace mitpar::plant

#include "host_sim/plant/jr3_frame.hpp"

namespace mitpar::plant {
namespace {

std::uint16_t checksum(const std::array<std::uint16_t, kJr3FrameWords>& w) {
    unsigned sum = 0;
    for (int i = 1; i <= kJr3Channels; ++i) {
        sum += w[i];
    }
    return static_cast<std::uint16_t>(sum & 0xFFu);
}

}  // namespace

std::array<std::uint16_t, kJr3FrameWords> serialise(const Jr3Frame& frame) {
    std::array<std::uint16_t, kJr3FrameWords> w{};
    w[0] = static_cast<std::uint16_t>(0x8000u | (frame.sequence & 0x0FFFu));
    for (int i = 0; i < kJr3Channels; ++i) {
        w[i + 1] =
            static_cast<std::uint16_t>(static_cast<std::uint16_t>(frame.counts[i]) & 0x7FFFu);
    }
    w[7] = static_cast<std::uint16_t>(0xC000u | (checksum(w) << 6) | (frame.saturated & 0x3Fu));
    return w;
}

Jr3ParseError parse(const std::array<std::uint16_t, kJr3FrameWords>& w, Jr3Frame& out) {
    if ((w[0] & 0xC000u) != 0x8000u) {
        return Jr3ParseError::kBadHeader;
    }
    for (int i = 1; i <= kJr3Channels; ++i) {
        if ((w[i] & 0x8000u) != 0) {
            return Jr3ParseError::kBadData;
        }
    }
    if ((w[7] & 0xC000u) != 0xC000u) {
        return Jr3ParseError::kBadTrailer;
    }
    if (((w[7] >> 6) & 0xFFu) != checksum(w)) {
        return Jr3ParseError::kBadChecksum;
    }
    out.sequence = static_cast<std::uint16_t>(w[0] & 0x0FFFu);
    for (int i = 0; i < kJr3Channels; ++i) {
        const std::uint16_t raw = w[i + 1];
        // Sign-extend 15 bits.
        out.counts[i] = static_cast<std::int16_t>((raw & 0x4000u) != 0 ? (raw | 0x8000u) : raw);
    }
    out.saturated = static_cast<std::uint8_t>(w[7] & 0x3Fu);
    return Jr3ParseError::kOk;
}

}  // namespace mitpar::plant

// The JR3 word stream on the MVME340 handshake port: the project's one definition of it.
// The firmware decodes it and the host plant simulation encodes it, both from this file.
//
// The 1988 parallel output of the JR3 interface is undocumented (boards-research.md §5.2).
// This format is modelled on the JR3 serial frame (a channel number and a 16-bit value;
// channel 0 excitation, 1-6 raw coupled Fx Fy Fz Mx My Mz, 7 calibration). A user with
// the real manual changes this file and its tests, nothing else.
//
// Words: 16 bits, one per port handshake (the port delivers whole words).
//
// Frame: two words, a header word then a data word.
//   header  bits 15-12  sync pattern 1010 (kSyncPattern)
//           bits 11-8   channel 0-15 (kChannel*; 8-15 are reserved: decoded, ignored)
//           bits  7-4   frame counter: +1 (mod 16) for every frame sent, whatever the
//                       channel, so a receiver can count lost frames
//           bits  3-2   zero
//           bit   1     parity: set so that the whole header word has an even number
//                       of ones (any single flipped bit makes the header invalid)
//           bit   0     1: marks a header
//   data    signed 16-bit two's complement with bit 0 always 0 (the JR3 converts to
//           15 bits, left-aligned); that bit tells data from headers after a lost word.
//           Channels 1-6: raw coupled counts, ±16384 = full scale of the axis.
//           One step is therefore 2 counts: 0.003 lb on Fx/Fy at ±25 lb (the
//           thesis quotes 0.0015 lb, i.e. 1 count; its "first 2 bits noisy" hides both).
//           Channel 0: excitation counts. Channel 7: bits 15-9 calibration address,
//           bits 8-1 calibration byte (the firmware keeps the latest; the decoupling
//           matrix itself is configured from the calibration sheet).
//
// Scan: frames of channels 1, 2, 3, 4, 5, 6 in that order, then one auxiliary frame
// (channel 0 or 7; the encoder's caller chooses). A complete sample is channels 1-6 in
// order in consecutive frames (consecutive counters). Auxiliary frames may appear
// anywhere without breaking a sample; a receiver does not need them.
//
// Decoder behaviour (Jr3Decoder):
//   - A word with bit 0 = 0 where a header is expected, or a header that fails its sync,
//     zero bits or parity: one sync loss; words are then discarded until a valid header.
//   - A header where a data word is expected (its data word was lost): one sync loss and
//     one missed frame; the new header is used at once.
//   - A gap in the frame counter between consecutive headers adds the gap to the missed
//     frames (a gap of 16 or more frames aliases: liveness catches long outages).
//   - Any loss discards the sample being assembled; a channel never shifts because every
//     value is placed by the channel number in its own header.
//   - A garbled data word that keeps bit 0 = 0 cannot be detected by this format.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace mitpar::firmware::force_io {

inline constexpr std::uint16_t kSyncPattern = 0xA;  // header bits 15-12
inline constexpr unsigned kCounterModulo = 16;

inline constexpr std::uint8_t kChannelExcitation = 0;
inline constexpr std::uint8_t kChannelFx = 1;  // 1-6: Fx Fy Fz Mx My Mz
inline constexpr std::uint8_t kChannelMz = 6;
inline constexpr std::uint8_t kChannelCalibration = 7;

inline constexpr std::int16_t kFullScaleCounts = 16384;
inline constexpr std::size_t kRawChannels = 6;
inline constexpr std::size_t kWordsPerFrame = 2;
inline constexpr std::size_t kFramesPerScan = kRawChannels + 1;
inline constexpr std::size_t kWordsPerScan = kFramesPerScan * kWordsPerFrame;

// Raw coupled counts of channels 1-6, in channel order.
using RawCounts = std::array<std::int16_t, kRawChannels>;

struct Jr3Frame {
    std::uint8_t channel = 0;  // 0-15
    std::uint8_t counter = 0;  // 0-15
    std::int16_t value = 0;    // bit 0 is 0 on the wire
};

constexpr bool is_header_word(std::uint16_t word) {
    return (word & 1U) != 0;
}

// Folded by halves (four shifts, not sixteen): every word of the stream is checked.
constexpr bool has_even_parity(std::uint16_t word) {
    unsigned folded = word;
    folded ^= folded >> 8;
    folded ^= folded >> 4;
    folded ^= folded >> 2;
    folded ^= folded >> 1;
    return (folded & 1U) == 0;
}

constexpr std::uint16_t encode_header(std::uint8_t channel, std::uint8_t counter) {
    const auto word = static_cast<std::uint16_t>((kSyncPattern << 12) | ((channel & 0xFU) << 8) |
                                                 ((counter & 0xFU) << 4) | 1U);
    return has_even_parity(word) ? word : static_cast<std::uint16_t>(word | 0x2U);
}

constexpr bool is_valid_header(std::uint16_t word) {
    return is_header_word(word) && (word >> 12) == kSyncPattern && (word & 0xCU) == 0 &&
           has_even_parity(word);
}

constexpr std::uint8_t header_channel(std::uint16_t header) {
    return static_cast<std::uint8_t>((header >> 8) & 0xFU);
}

constexpr std::uint8_t header_counter(std::uint16_t header) {
    return static_cast<std::uint8_t>((header >> 4) & 0xFU);
}

// Bit 0 is dropped, as the 15-bit conversion does (odd values round towards -infinity).
constexpr std::uint16_t encode_data(std::int16_t value) {
    return static_cast<std::uint16_t>(static_cast<std::uint16_t>(value) & 0xFFFEU);
}

constexpr std::int16_t decode_data(std::uint16_t word) {
    return static_cast<std::int16_t>(word);
}

constexpr std::array<std::uint16_t, kWordsPerFrame> encode_frame(const Jr3Frame& frame) {
    return {encode_header(frame.channel, frame.counter), encode_data(frame.value)};
}

// Channel 7 payload: a 7-bit calibration address and a byte.
constexpr std::int16_t calibration_value(std::uint8_t address, std::uint8_t byte) {
    return static_cast<std::int16_t>(
        static_cast<std::uint16_t>(((address & 0x7FU) << 9) | (static_cast<unsigned>(byte) << 1)));
}

// The sensor side: numbers the frames and lays out scans. Used by the plant simulation
// and the tests.
class Jr3Encoder {
  public:
    std::array<std::uint16_t, kWordsPerFrame> frame(std::uint8_t channel, std::int16_t value) {
        const Jr3Frame next{channel, counter_, value};
        counter_ = static_cast<std::uint8_t>((counter_ + 1) % kCounterModulo);
        return encode_frame(next);
    }

    // One scan (channels 1-6, then the auxiliary frame) into words; returns kWordsPerScan,
    // or 0 and writes nothing when words is too small.
    std::size_t scan(const RawCounts& raw, std::uint8_t aux_channel, std::int16_t aux_value,
                     std::span<std::uint16_t> words) {
        if (words.size() < kWordsPerScan) {
            return 0;
        }
        std::size_t at = 0;
        for (std::size_t i = 0; i < kRawChannels; ++i) {
            const auto pair = frame(static_cast<std::uint8_t>(kChannelFx + i), raw[i]);
            words[at++] = pair[0];
            words[at++] = pair[1];
        }
        const auto aux = frame(aux_channel, aux_value);
        words[at++] = aux[0];
        words[at++] = aux[1];
        return at;
    }

    std::uint8_t next_counter() const { return counter_; }

  private:
    std::uint8_t counter_ = 0;
};

struct Jr3StreamCounters {
    std::uint32_t frames = 0;              // complete frames decoded
    std::uint32_t samples = 0;             // complete 6-channel samples
    std::uint32_t sync_losses = 0;         // times the decoder lost the frame boundary
    std::uint32_t missed_frames = 0;       // frames known lost (counter gaps, lost data)
    std::uint32_t discarded_words = 0;     // words thrown away while hunting for a header
    std::uint32_t incomplete_samples = 0;  // partly assembled samples dropped by a loss
};

enum class DecodeOutcome {
    kNone,    // the word was consumed; no frame completed
    kFrame,   // a frame completed (last_frame()); no sample yet
    kSample,  // a frame completed a 6-channel sample (sample())
};

// Bounded work per word, no allocation: safe to run at the sensor's word rate.
class Jr3Decoder {
  public:
    DecodeOutcome push(std::uint16_t word);

    const RawCounts& sample() const { return sample_; }
    const Jr3Frame& last_frame() const { return last_frame_; }
    const Jr3StreamCounters& counters() const { return counters_; }
    std::int16_t excitation() const { return excitation_; }
    std::int16_t calibration() const { return calibration_; }
    bool in_sync() const { return state_ != State::kHunting; }

  private:
    enum class State { kHunting, kHeaderExpected, kDataExpected };

    DecodeOutcome take_header(std::uint16_t word);
    DecodeOutcome take_data(std::uint16_t word);
    DecodeOutcome assemble(const Jr3Frame& frame);
    void lose_sync();
    void drop_partial_sample();

    State state_ = State::kHunting;
    std::uint16_t header_ = 0;
    bool counter_known_ = false;
    std::uint8_t expected_counter_ = 0;
    std::uint8_t next_channel_ = 0;  // 0: waiting for channel 1
    RawCounts partial_{};
    RawCounts sample_{};
    Jr3Frame last_frame_{};
    std::int16_t excitation_ = 0;
    std::int16_t calibration_ = 0;
    Jr3StreamCounters counters_{};
};

}  // namespace mitpar::firmware::force_io

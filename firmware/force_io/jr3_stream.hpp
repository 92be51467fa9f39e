// The JR3 word stream on the MVME340 handshake port: the project's one definition of it.
// The firmware decodes it and the host plant simulation encodes it, both from this file.
//
// No public description of the 1988 JR3 interface's parallel output was found.
// This format is modelled on the JR3 serial frame (a channel number and a 16-bit value;
// channel 0 excitation, 1-6 raw coupled Fx Fy Fz Mx My Mz, 7 calibration). A user with
// the real manual changes this file and its tests, nothing else.
//
// Words: 16 bits, one per port handshake (the port delivers whole words).
//
// Scan: eight words, a header word then seven data words: channels 1, 2, 3, 4, 5, 6 in
// that order, then one auxiliary channel (0 or 7; the encoder's caller chooses). One
// header a scan, not one a value: the force/IO board's port ISR takes 8 words a
// millisecond instead of 14.
//   header  bits 15-12  sync pattern 1010 (kSyncPattern)
//           bits 11-8   the scan's auxiliary channel (kChannel*; 1-6 and 8-15 are
//                       reserved: that scan's auxiliary value is decoded, ignored)
//           bits  7-4   scan counter: +1 (mod 16) for every scan sent, so a receiver
//                       can count lost scans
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
// Decoder behaviour (Jr3Decoder):
//   - A word with bit 0 = 0 where a header is expected, or a header that fails its sync,
//     zero bits or parity: one sync loss; words are then discarded until a valid header.
//   - A header where a data word is expected (the scan came short: a word was lost): one
//     sync loss, the scan's missing values counted as missed frames; the new header is
//     used at once.
//   - A gap in the scan counter between consecutive headers adds the gap's values
//     (kFramesPerScan a scan) to the missed frames (a gap of 16 or more scans aliases:
//     liveness catches long outages).
//   - A sample is handed out only when its whole scan has come: a lost word shifts the
//     values after it, and only the next header arriving early shows that. Any loss
//     discards the scan being assembled.
//   - A garbled data word that keeps bit 0 = 0 cannot be detected by this format, nor
//     can a lost data word followed by a lost header (the scan then looks whole).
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
inline constexpr std::size_t kFramesPerScan = kRawChannels + 1;  // values: channels 1-6, aux
inline constexpr std::size_t kWordsPerScan = 1 + kFramesPerScan;

// Raw coupled counts of channels 1-6, in channel order.
using RawCounts = std::array<std::int16_t, kRawChannels>;

// One value of a scan: its channel, the scan's counter, the value.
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

// Channel 7 payload: a 7-bit calibration address and a byte.
constexpr std::int16_t calibration_value(std::uint8_t address, std::uint8_t byte) {
    return static_cast<std::int16_t>(
        static_cast<std::uint16_t>(((address & 0x7FU) << 9) | (static_cast<unsigned>(byte) << 1)));
}

// The sensor side: numbers the scans and lays them out. Used by the plant simulation and
// the tests.
class Jr3Encoder {
  public:
    // One scan (channels 1-6, then the auxiliary value) into words; returns kWordsPerScan,
    // or 0 and writes nothing when words is too small.
    std::size_t scan(const RawCounts& raw, std::uint8_t aux_channel, std::int16_t aux_value,
                     std::span<std::uint16_t> words) {
        if (words.size() < kWordsPerScan) {
            return 0;
        }
        std::size_t at = 0;
        words[at++] = encode_header(aux_channel, counter_);
        for (const std::int16_t value : raw) {
            words[at++] = encode_data(value);
        }
        words[at++] = encode_data(aux_value);
        counter_ = static_cast<std::uint8_t>((counter_ + 1) % kCounterModulo);
        return at;
    }

    std::uint8_t next_counter() const { return counter_; }

  private:
    std::uint8_t counter_ = 0;
};

struct Jr3StreamCounters {
    std::uint32_t frames = 0;              // values decoded (kFramesPerScan a scan)
    std::uint32_t samples = 0;             // complete 6-channel samples
    std::uint32_t sync_losses = 0;         // times the decoder lost the scan boundary
    std::uint32_t missed_frames = 0;       // values known lost (counter gaps, short scans)
    std::uint32_t discarded_words = 0;     // words thrown away while hunting for a header
    std::uint32_t incomplete_samples = 0;  // partly assembled scans dropped by a loss
};

enum class DecodeOutcome {
    kNone,    // the word was consumed; no value completed (a header, a discarded word)
    kFrame,   // a value was decoded (last_frame()); no sample yet
    kSample,  // the value completed a scan and so a 6-channel sample (sample())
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
    DecodeOutcome complete_scan();
    void lose_sync();
    void drop_partial_scan();

    State state_ = State::kHunting;
    std::uint16_t header_ = 0;
    bool counter_known_ = false;
    std::uint8_t expected_counter_ = 0;
    std::size_t next_value_ = 0;  // index in the scan of the next data word
    RawCounts partial_{};
    std::int16_t partial_aux_ = 0;
    RawCounts sample_{};
    Jr3Frame last_frame_{};
    std::int16_t excitation_ = 0;
    std::int16_t calibration_ = 0;
    Jr3StreamCounters counters_{};
};

}  // namespace mitpar::firmware::force_io

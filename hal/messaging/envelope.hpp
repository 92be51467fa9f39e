// The envelope every message travels in, in a ring slot or a topic record:
//
//   word 0  header    type (bits 31..16) | length in words (15..8) | ~length (7..0)
//   word 1  sequence  per-channel counter (rings) or generation (topics); 0 is never used
//   word 2  crc       CRC-32 over header, sequence and the payload words
//   word 3… payload   `length` words
//
// The length is guarded twice (its complement in the header, then the CRC) so that a
// single flipped length bit cannot move the CRC window and slip through.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/shared_window.hpp"
#include "hal/status.hpp"

namespace mitpar::hal::messaging {

// The most payload an envelope carries; a channel may give its envelopes less room.
inline constexpr std::size_t kEnvelopeMaxPayloadWords = 32;
inline constexpr std::size_t kEnvelopeHeaderWord = 0;
inline constexpr std::size_t kEnvelopeSequenceWord = 1;
inline constexpr std::size_t kEnvelopeCrcWord = 2;
inline constexpr std::size_t kEnvelopePayloadWord = 3;
inline constexpr std::size_t kEnvelopeOverheadWords = 3;

constexpr std::size_t envelope_words(std::size_t payload_words) {
    return kEnvelopeOverheadWords + payload_words;
}

// A message as the caller sees it: a local copy, never a view into shared memory.
struct Message {
    std::uint16_t type = 0;
    std::uint16_t length = 0;  // payload words
    std::uint32_t sequence = 0;
    std::uint32_t payload[kEnvelopeMaxPayloadWords] = {};
};

std::uint32_t encode_header(std::uint16_t type, std::uint16_t length);
// False if the length and its complement disagree or the length exceeds kEnvelopeMaxPayloadWords.
bool decode_header(std::uint32_t header, std::uint16_t& type, std::uint16_t& length);
std::uint32_t envelope_crc(std::uint32_t header, std::uint32_t sequence,
                           const std::uint32_t* payload, std::size_t length);

// Writes payload, CRC, header and the sequence word last (the reader trusts nothing
// until whoever publishes the envelope says so: ring head or topic generation).
// kInvalidArgument if the message does not fit the window.
Status write_envelope(SharedWindow envelope, std::uint16_t type, std::uint32_t sequence,
                      const std::uint32_t* payload, std::uint16_t length);
Status write_envelope(SharedWindow envelope, const Message& message);
// Copies the envelope out of shared memory, then checks it: kCorrupt if the header,
// the length (against the window too) or the CRC is wrong; `out` is then unspecified.
Status read_envelope(SharedWindow envelope, Message& out);

// The last envelope a reader verified. An envelope equal to it word for word has the
// CRC it had, so the reader takes it without computing the CRC again: the same verdict
// for the price of a compare (a latest-value topic is read far more often than written).
struct VerifiedEnvelope {
    bool valid = false;
    std::uint32_t header = 0;
    std::uint32_t crc = 0;
    Message message{};
};
// read_envelope that skips the CRC for an envelope equal to `last`, and remembers each
// envelope that passes its CRC.
Status read_envelope(SharedWindow envelope, Message& out, VerifiedEnvelope& last);

}  // namespace mitpar::hal::messaging

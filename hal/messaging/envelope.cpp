#include "hal/messaging/envelope.hpp"

#include "hal/messaging/crc32.hpp"

namespace mitpar::hal::messaging {

std::uint32_t encode_header(std::uint16_t type, std::uint16_t length) {
    const std::uint32_t len = length & 0xFFu;
    return (static_cast<std::uint32_t>(type) << 16) | (len << 8) | (~len & 0xFFu);
}

bool decode_header(std::uint32_t header, std::uint16_t& type, std::uint16_t& length) {
    const std::uint32_t len = (header >> 8) & 0xFFu;
    if ((header & 0xFFu) != (~len & 0xFFu) || len > kMaxPayloadWords) {
        return false;
    }
    type = static_cast<std::uint16_t>(header >> 16);
    length = static_cast<std::uint16_t>(len);
    return true;
}

std::uint32_t envelope_crc(std::uint32_t header, std::uint32_t sequence,
                           const std::uint32_t* payload, std::size_t length) {
    Crc32 crc;
    crc.add_word(header);
    crc.add_word(sequence);
    crc.add_words(payload, length);
    return crc.value();
}

Status write_envelope(SharedWindow envelope, std::uint16_t type, std::uint32_t sequence,
                      const std::uint32_t* payload, std::uint16_t length) {
    if (length > kMaxPayloadWords || (payload == nullptr && length != 0) ||
        envelope.word_count < envelope_words(length)) {
        return Status::kInvalidArgument;
    }
    const std::uint32_t header = encode_header(type, length);
    for (std::size_t i = 0; i < length; ++i) {
        envelope.store(kEnvelopePayloadWord + i, payload[i]);
    }
    envelope.store(kEnvelopeCrcWord, envelope_crc(header, sequence, payload, length));
    envelope.store(kEnvelopeHeaderWord, header);
    envelope.store(kEnvelopeSequenceWord, sequence);
    return Status::kOk;
}

Status write_envelope(SharedWindow envelope, const Message& message) {
    return write_envelope(envelope, message.type, message.sequence, message.payload,
                          message.length);
}

Status read_envelope(SharedWindow envelope, Message& out) {
    if (envelope.word_count < kEnvelopeOverheadWords) {
        return Status::kCorrupt;
    }
    // Each shared word is read exactly once; every check runs on the local copy.
    const std::uint32_t header = envelope.load(kEnvelopeHeaderWord);
    out.sequence = envelope.load(kEnvelopeSequenceWord);
    const std::uint32_t stored_crc = envelope.load(kEnvelopeCrcWord);
    if (!decode_header(header, out.type, out.length) ||
        envelope.word_count < envelope_words(out.length)) {
        return Status::kCorrupt;
    }
    for (std::size_t i = 0; i < out.length; ++i) {
        out.payload[i] = envelope.load(kEnvelopePayloadWord + i);
    }
    if (envelope_crc(header, out.sequence, out.payload, out.length) != stored_crc) {
        return Status::kCorrupt;
    }
    return Status::kOk;
}

}  // namespace mitpar::hal::messaging

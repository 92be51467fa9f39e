#include "hal/messaging/envelope.hpp"

#include "hal/messaging/crc32.hpp"

namespace mitpar::hal::messaging {

std::uint32_t encode_header(std::uint16_t type, std::uint16_t length) {
    const std::uint32_t len = length & 0xFFu;
    return (static_cast<std::uint32_t>(type) << 16) | (len << 8) | (~len & 0xFFu);
}

bool decode_header(std::uint32_t header, std::uint16_t& type, std::uint16_t& length) {
    const std::uint32_t len = (header >> 8) & 0xFFu;
    if ((header & 0xFFu) != (~len & 0xFFu) || len > kEnvelopeMaxPayloadWords) {
        return false;
    }
    type = static_cast<std::uint16_t>(header >> 16);
    length = static_cast<std::uint16_t>(len);
    return true;
}

std::uint32_t envelope_crc(std::uint32_t header, std::uint32_t sequence,
                           const std::uint32_t* payload, std::size_t length) {
    Crc32 crc;
    crc.add_words(header, sequence, payload, length);
    return crc.value();
}

Status write_envelope(SharedWindow envelope, std::uint16_t type, std::uint32_t sequence,
                      const std::uint32_t* payload, std::uint16_t length) {
    if (length > kEnvelopeMaxPayloadWords || (payload == nullptr && length != 0) ||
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

namespace {

// Copies the envelope out of shared memory, each shared word read exactly once, and
// checks its header and length; every later check runs on the local copy.
bool copy_envelope(SharedWindow envelope, Message& out, std::uint32_t& header,
                   std::uint32_t& stored_crc) {
    if (envelope.word_count < kEnvelopeOverheadWords) {
        return false;
    }
    header = envelope.load(kEnvelopeHeaderWord);
    out.sequence = envelope.load(kEnvelopeSequenceWord);
    stored_crc = envelope.load(kEnvelopeCrcWord);
    if (!decode_header(header, out.type, out.length) ||
        envelope.word_count < envelope_words(out.length)) {
        return false;
    }
    for (std::size_t i = 0; i < out.length; ++i) {
        out.payload[i] = envelope.load(kEnvelopePayloadWord + i);
    }
    return true;
}

bool crc_holds(std::uint32_t header, const Message& m, std::uint32_t stored_crc) {
    return envelope_crc(header, m.sequence, m.payload, m.length) == stored_crc;
}

// The header fixes type and length, so equal headers leave sequence, CRC and payload.
bool same_envelope(const VerifiedEnvelope& last, std::uint32_t header, const Message& m,
                   std::uint32_t stored_crc) {
    if (!last.valid || last.header != header || last.crc != stored_crc ||
        last.message.sequence != m.sequence) {
        return false;
    }
    for (std::size_t i = 0; i < m.length; ++i) {
        if (last.message.payload[i] != m.payload[i]) {
            return false;
        }
    }
    return true;
}

}  // namespace

Status read_envelope(SharedWindow envelope, Message& out) {
    std::uint32_t header = 0;
    std::uint32_t stored_crc = 0;
    if (!copy_envelope(envelope, out, header, stored_crc) || !crc_holds(header, out, stored_crc)) {
        return Status::kCorrupt;
    }
    return Status::kOk;
}

Status read_envelope(SharedWindow envelope, Message& out, VerifiedEnvelope& last) {
    std::uint32_t header = 0;
    std::uint32_t stored_crc = 0;
    if (!copy_envelope(envelope, out, header, stored_crc)) {
        return Status::kCorrupt;
    }
    if (same_envelope(last, header, out, stored_crc)) {
        return Status::kOk;
    }
    if (!crc_holds(header, out, stored_crc)) {
        return Status::kCorrupt;
    }
    last.valid = true;
    last.header = header;
    last.crc = stored_crc;
    // The words same_envelope() compares, not the whole Message's room.
    last.message.type = out.type;
    last.message.length = out.length;
    last.message.sequence = out.sequence;
    for (std::size_t i = 0; i < out.length; ++i) {
        last.message.payload[i] = out.payload[i];
    }
    return Status::kOk;
}

}  // namespace mitpar::hal::messaging

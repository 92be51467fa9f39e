// The cell's message decoders on any message an envelope can carry (the envelope's CRC
// only says the words are as sent, not that a peer sent good ones): the input is a type,
// a length and payload words, decoded as every message. A decoder either refuses it
// (kCorrupt) or gives a message that encodes to words that decode to the same message.
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/messages.hpp"
#include "hal/messaging/envelope.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace msg = mitpar::hal::messaging;
namespace protocol = mitpar::protocol;
using mitpar::hal::Status;

namespace {

bool same_words(const msg::Message& a, const msg::Message& b) {
    if (a.type != b.type || a.length != b.length)
        return false;
    for (std::size_t i = 0; i < a.length; ++i)
        if (a.payload[i] != b.payload[i])
            return false;
    return true;
}

template <typename M>
void decode_as(const msg::Message& wire) {
    M decoded;
    const Status status = protocol::decode(wire, decoded);
    if (status != Status::kOk) {
        MITPAR_FUZZ_CHECK(status == Status::kCorrupt);
        return;
    }
    MITPAR_FUZZ_CHECK(wire.type == static_cast<std::uint16_t>(M::kType));
    msg::Message encoded;
    protocol::encode(decoded, encoded);
    MITPAR_FUZZ_CHECK(encoded.length <= msg::kEnvelopeMaxPayloadWords);
    M again;
    MITPAR_FUZZ_CHECK(protocol::decode(encoded, again) == Status::kOk);
    msg::Message reencoded;
    protocol::encode(again, reencoded);
    MITPAR_FUZZ_CHECK(same_words(encoded, reencoded));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 3)
        return 0;
    msg::Message wire;
    // Types are small numbers: most inputs name one (the high byte only now and then).
    wire.type = static_cast<std::uint16_t>((data[0] & 0x80 ? data[1] << 8 : 0) | (data[0] & 0x7F));
    wire.length = static_cast<std::uint16_t>(data[2] % (msg::kEnvelopeMaxPayloadWords + 1));
    for (std::size_t i = 0; i < wire.length; ++i)
        for (std::size_t b = 0; b < 4; ++b) {
            const std::size_t at = 3 + 4 * i + b;
            wire.payload[i] = wire.payload[i] << 8 | (at < size ? data[at] : 0);
        }
    decode_as<protocol::SetPoint>(wire);
    decode_as<protocol::ServoStatus>(wire);
    decode_as<protocol::ForceSample>(wire);
    decode_as<protocol::Settled>(wire);
    decode_as<protocol::Abort>(wire);
    decode_as<protocol::Heartbeat>(wire);
    decode_as<protocol::AssemblyRecord>(wire);
    decode_as<protocol::TableChunk>(wire);
    decode_as<protocol::BranchPointRecord>(wire);
    decode_as<protocol::OffsetResetDone>(wire);
    decode_as<protocol::ForceCommand>(wire);
    decode_as<protocol::MoveDone>(wire);
    decode_as<protocol::ProbeRecord>(wire);
    return 0;
}

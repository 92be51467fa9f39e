// read_envelope on any words (the first byte, when odd, has the CRC made good for the
// length the header claims, so the checks behind it run): a message it takes fits the
// window and kEnvelopeMaxPayloadWords and writes back to an envelope that reads the same;
// the remembering reader gives the same verdict as the plain one, first and second time.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hal/messaging/envelope.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/hal/messaging/shared_words.hpp"

namespace msg = mitpar::hal::messaging;
using mitpar::hal::SharedWindow;
using mitpar::hal::Status;

namespace {

bool same(const msg::Message& a, const msg::Message& b) {
    if (a.type != b.type || a.length != b.length || a.sequence != b.sequence)
        return false;
    for (std::size_t i = 0; i < a.length; ++i)
        if (a.payload[i] != b.payload[i])
            return false;
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0 || size > 4 * 64 + 1)
        return 0;
    std::vector<std::uint32_t> words = mitpar::fuzz::words_of(data + 1, size - 1);
    if ((data[0] & 1) != 0 && words.size() >= msg::kEnvelopeOverheadWords) {
        const std::uint16_t length = static_cast<std::uint16_t>((words[0] >> 8) & 0xFF);
        if (msg::kEnvelopeOverheadWords + length <= words.size())
            words[msg::kEnvelopeCrcWord] =
                msg::envelope_crc(words[0], words[1], &words[msg::kEnvelopePayloadWord], length);
    }
    const SharedWindow window{words.data(), words.size()};

    msg::Message plain;
    const Status verdict = msg::read_envelope(window, plain);
    msg::VerifiedEnvelope last;
    for (int pass = 0; pass < 2; ++pass) {
        msg::Message remembered;
        MITPAR_FUZZ_CHECK(msg::read_envelope(window, remembered, last) == verdict);
        MITPAR_FUZZ_CHECK(verdict != Status::kOk || same(remembered, plain));
    }
    if (verdict != Status::kOk)
        return 0;
    MITPAR_FUZZ_CHECK(plain.length <= msg::kEnvelopeMaxPayloadWords);
    MITPAR_FUZZ_CHECK(msg::envelope_words(plain.length) <= words.size());

    std::vector<std::uint32_t> copy(msg::envelope_words(plain.length));
    const SharedWindow rewritten{copy.data(), copy.size()};
    MITPAR_FUZZ_CHECK(msg::write_envelope(rewritten, plain) == Status::kOk);
    msg::Message again;
    MITPAR_FUZZ_CHECK(msg::read_envelope(rewritten, again) == Status::kOk);
    MITPAR_FUZZ_CHECK(same(again, plain));
    return 0;
}

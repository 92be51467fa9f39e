// A peer's shared block as any words: the first byte picks a start (bit 0: the learner's
// DPRAM as its image formats it, else zeroes) and whether the directory's CRC is made good
// afterwards (bit 1); the rest are stores of any word anywhere in the block (index, value).
// A peer attaches, looks up every channel in the directory, and reads every ring and topic
// it finds: each channel's window lies inside the block, and each message read fits its
// channel.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "firmware/protocol/cell_channels.hpp"
#include "hal/messaging/crc32.hpp"
#include "hal/messaging/envelope.hpp"
#include "hal/messaging/ring.hpp"
#include "hal/messaging/shared_block.hpp"
#include "hal/messaging/topic.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace msg = mitpar::hal::messaging;
namespace protocol = mitpar::protocol;
using mitpar::hal::BoardId;
using mitpar::hal::SharedWindow;
using mitpar::hal::Status;

namespace {

constexpr std::size_t kCountWord = 5;
constexpr std::size_t kCrcWord = 6;

// The directory CRC for the channel count the block claims (format's own rule).
void reseal(std::vector<std::uint32_t>& words) {
    const std::size_t count = words[kCountWord] % (msg::kMaxChannels + 1);
    const std::size_t end = msg::kBlockHeaderWords + count * msg::kDirectoryEntryWords;
    if (end > words.size())
        return;
    msg::Crc32 crc;
    for (std::size_t i = 1; i < end; ++i)
        if (i != kCrcWord)
            crc.add_word(words[i]);
    words[kCrcWord] = crc.value();
}

bool inside(const SharedWindow& part, const std::vector<std::uint32_t>& whole) {
    const volatile std::uint32_t* first = whole.data();
    return part.words >= first && part.words + part.word_count <= first + whole.size();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0 || size > 4096)
        return 0;
    std::vector<std::uint32_t> words(
        msg::block_words(protocol::kLearnerDpram, std::size(protocol::kLearnerDpram)));
    const SharedWindow block{words.data(), words.size()};
    if ((data[0] & 1) != 0)
        MITPAR_FUZZ_CHECK(msg::format_block(block, BoardId::kLearner, protocol::kLearnerDpram,
                                            std::size(protocol::kLearnerDpram))
                              .ok());
    for (std::size_t at = 1; at + 6 <= size; at += 6) {
        const std::size_t index = (data[at] << 8 | data[at + 1]) % words.size();
        words[index] = static_cast<std::uint32_t>(data[at + 2]) << 24 |
                       static_cast<std::uint32_t>(data[at + 3]) << 16 |
                       static_cast<std::uint32_t>(data[at + 4]) << 8 | data[at + 5];
    }
    if ((data[0] & 2) != 0)
        reseal(words);

    msg::SharedBlock peer;
    if (!peer.attach(block).ok())
        return 0;
    MITPAR_FUZZ_CHECK(peer.channel_count() <= msg::kMaxChannels);
    for (std::size_t i = 0; i < peer.channel_count(); ++i) {
        const msg::ChannelEntry& entry = peer.entry(i);
        SharedWindow channel;
        if (!peer.channel(entry.id, entry.kind, channel).ok())
            continue;
        MITPAR_FUZZ_CHECK(inside(channel, words));
        if (entry.kind == msg::ChannelKind::kRing) {
            msg::RingConsumer ring;
            if (ring.attach(channel) != Status::kOk)
                continue;
            const std::size_t most = ring.geometry().max_payload_words();
            ring.drain([&](const msg::Message& m) { MITPAR_FUZZ_CHECK(m.length <= most); }, 64);
        } else {
            msg::TopicReader topic;
            if (topic.attach(channel) != Status::kOk)
                continue;
            for (int read = 0; read < 2; ++read) {
                msg::Message m;
                msg::TopicUpdate update;
                if (topic.read(m, update) == Status::kOk)
                    MITPAR_FUZZ_CHECK(msg::envelope_words(m.length) < channel.word_count);
            }
        }
    }
    return 0;
}

#include "hal/messaging/shared_block.hpp"

#include <gtest/gtest.h>

#include "hal/messaging/ring.hpp"
#include "hal/messaging/topic.hpp"
#include "tests/hal/messaging/word_buffer.hpp"

namespace mitpar::hal::messaging {
namespace {

constexpr ChannelSpec kSpecs[] = {
    {1, ChannelKind::kRing, Party::kLearner, Party::kServo, 16, 11},
    {2, ChannelKind::kTopic, Party::kServo, Party::kLearner, 0, 16},
    {3, ChannelKind::kRing, Party::kForceIo, Party::kServo, 4, 6},
};
constexpr std::size_t kSpecCount = sizeof kSpecs / sizeof kSpecs[0];

struct BlockFixture : ::testing::Test {
    BlockFixture() : buffer(block_words(kSpecs, kSpecCount) + 5) {
        EXPECT_TRUE(format_block(buffer.window(), BoardId::kServo, kSpecs, kSpecCount).ok());
    }
    BlockError attach_error() { return SharedBlock{}.attach(buffer.window()).error; }
    test::WordBuffer buffer;
};

TEST_F(BlockFixture, PeerFindsEveryChannelReadyToUse) {
    SharedBlock block;
    ASSERT_TRUE(block.attach(buffer.window()).ok());
    EXPECT_EQ(block.owner(), BoardId::kServo);
    ASSERT_EQ(block.channel_count(), kSpecCount);
    EXPECT_EQ(block.entry(0).producer, Party::kLearner);
    EXPECT_EQ(block.entry(1).consumer, Party::kLearner);

    SharedWindow ring;
    ASSERT_TRUE(block.channel(1, ChannelKind::kRing, ring).ok());
    EXPECT_EQ(ring.word_count, ring_words(16, 11));
    RingProducer producer;
    ASSERT_EQ(producer.attach(ring), Status::kOk);
    EXPECT_EQ(producer.geometry().capacity, 16u);
    EXPECT_EQ(producer.geometry().max_payload_words(), 11u);

    SharedWindow topic;
    ASSERT_TRUE(block.channel(2, ChannelKind::kTopic, topic).ok());
    TopicReader reader;
    ASSERT_EQ(reader.attach(topic), Status::kOk);
    Message m;
    TopicUpdate update;
    EXPECT_EQ(reader.read(m, update), Status::kNotReady);

    // Channels do not overlap: filling one ring leaves the other intact.
    SharedWindow other;
    ASSERT_TRUE(block.channel(3, ChannelKind::kRing, other).ok());
    const std::uint32_t payload[11] = {};
    for (int i = 0; i < 16; ++i) {
        ASSERT_EQ(producer.push(1, payload, 11), Status::kOk);
    }
    RingConsumer consumer;
    ASSERT_EQ(consumer.attach(other), Status::kOk);
    EXPECT_EQ(consumer.pop(m), Status::kNotReady);
    EXPECT_EQ(reader.read(m, update), Status::kNotReady);
}

TEST_F(BlockFixture, WrongKindOrUnknownIdIsNoSuchChannel) {
    SharedBlock block;
    ASSERT_TRUE(block.attach(buffer.window()).ok());
    SharedWindow out;
    EXPECT_EQ(block.channel(2, ChannelKind::kRing, out).error, BlockError::kNoSuchChannel);
    EXPECT_EQ(block.channel(9, ChannelKind::kRing, out).error, BlockError::kNoSuchChannel);
}

TEST_F(BlockFixture, UnformattedWindowHasBadMagicAndIsNotReady) {
    test::WordBuffer blank(buffer.words.size());
    const BlockResult result = SharedBlock{}.attach(blank.window());
    EXPECT_EQ(result.error, BlockError::kBadMagic);
    EXPECT_EQ(result.status, Status::kNotReady);
}

TEST_F(BlockFixture, ByteSwappedBlockReportsWrongByteOrder) {
    for (auto& word : buffer.words) {
        word = __builtin_bswap32(word);
    }
    EXPECT_EQ(attach_error(), BlockError::kWrongByteOrder);
}

TEST_F(BlockFixture, OtherLayoutVersionIsRefused) {
    buffer.words[1] = kLayoutVersion + 1;
    EXPECT_EQ(attach_error(), BlockError::kBadVersion);
}

TEST_F(BlockFixture, TruncatedWindowIsTooSmall) {
    SharedBlock block;
    const std::size_t needed = block_words(kSpecs, kSpecCount);
    EXPECT_EQ(block.attach(buffer.window().slice(0, needed - 1)).error,
              BlockError::kWindowTooSmall);
    EXPECT_EQ(block.attach(buffer.window().slice(0, 3)).error, BlockError::kWindowTooSmall);
    EXPECT_TRUE(block.attach(buffer.window().slice(0, needed)).ok());
}

TEST_F(BlockFixture, EverySingleBitFlipInHeaderOrDirectoryIsRefused) {
    ASSERT_EQ(attach_error(), BlockError::kNone);
    const std::vector<std::uint32_t> pristine = buffer.words;
    const std::size_t end = kBlockHeaderWords + kSpecCount * kDirectoryEntryWords;
    for (std::size_t word = 0; word < end; ++word) {
        for (unsigned bit = 0; bit < 32; ++bit) {
            buffer.words = pristine;
            buffer.flip(word, bit);
            EXPECT_NE(attach_error(), BlockError::kNone) << "word " << word << " bit " << bit;
        }
    }
}

TEST(SharedBlockFormat, RefusesBadSpecsAndSmallWindows) {
    test::WordBuffer buffer(block_words(kSpecs, kSpecCount));
    ChannelSpec bad[] = {kSpecs[0], kSpecs[1]};
    bad[0].capacity = 12;
    EXPECT_EQ(format_block(buffer.window(), BoardId::kServo, bad, 2).error, BlockError::kBadSpec);
    bad[0] = kSpecs[0];
    bad[1].id = bad[0].id;
    EXPECT_EQ(format_block(buffer.window(), BoardId::kServo, bad, 2).error, BlockError::kBadSpec);
    const BlockResult small = format_block(buffer.window().slice(0, buffer.words.size() - 1),
                                           BoardId::kServo, kSpecs, kSpecCount);
    EXPECT_EQ(small.error, BlockError::kWindowTooSmall);
    EXPECT_EQ(small.status, Status::kOverflow);
}

TEST(SharedBlockFormat, ErrorsHaveNames) {
    EXPECT_STREQ(to_string(BlockError::kWrongByteOrder), "wrong byte order");
    EXPECT_STREQ(to_string(BlockError::kBadMagic), "bad magic (not formatted)");
}

}  // namespace
}  // namespace mitpar::hal::messaging

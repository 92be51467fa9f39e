#include "hal/messaging/topic.hpp"

#include <gtest/gtest.h>

#include "tests/hal/messaging/word_buffer.hpp"

namespace mitpar::hal::messaging {
namespace {

constexpr std::size_t kPayload = 3;

struct TopicFixture : ::testing::Test {
    TopicFixture() : buffer(topic_words(kPayload)) {
        EXPECT_EQ(format_topic(buffer.window(), kPayload), Status::kOk);
        EXPECT_EQ(writer.attach(buffer.window()), Status::kOk);
        EXPECT_EQ(reader.attach(buffer.window()), Status::kOk);
    }
    void publish(std::uint32_t value) {
        const std::uint32_t payload[kPayload] = {value, value + 1, value + 2};
        ASSERT_EQ(writer.publish(0x0301, payload, kPayload), Status::kOk);
    }
    test::WordBuffer buffer;
    TopicWriter writer;
    TopicReader reader;
    Message m;
    TopicUpdate update;
};

TEST_F(TopicFixture, NeverWrittenIsNotReady) {
    EXPECT_EQ(reader.read(m, update), Status::kNotReady);
}

TEST_F(TopicFixture, ReaderGetsLatestValueAndCountsWhatItMissed) {
    publish(10);
    ASSERT_EQ(reader.read(m, update), Status::kOk);
    EXPECT_EQ(m.payload[0], 10u);
    EXPECT_EQ(update.updates, 1u);
    EXPECT_EQ(update.missed, 0u);

    publish(20);
    publish(30);
    publish(40);
    ASSERT_EQ(reader.read(m, update), Status::kOk);
    EXPECT_EQ(m.payload[0], 40u);
    EXPECT_EQ(m.payload[2], 42u);
    EXPECT_EQ(update.updates, 3u);
    EXPECT_EQ(update.missed, 2u);

    ASSERT_EQ(reader.read(m, update), Status::kOk);
    EXPECT_EQ(update.updates, 0u);  // same value again
    EXPECT_EQ(reader.stats().missed, 2u);
}

// has_news is false exactly when a read could only hand over the value already read.
TEST_F(TopicFixture, NewsIsAGenerationNotYetReadGood) {
    EXPECT_FALSE(reader.has_news());  // never written
    publish(1);
    EXPECT_TRUE(reader.has_news());
    ASSERT_EQ(reader.read(m, update), Status::kOk);
    EXPECT_FALSE(reader.has_news());
    ASSERT_EQ(reader.read(m, update), Status::kOk);
    EXPECT_EQ(update.updates, 0u);  // what a reader skipping the read would have missed
    publish(2);
    EXPECT_TRUE(reader.has_news());

    buffer.flip(kTopicEnvelopeWord + 1, 4);  // a corrupt new value stays news until good
    EXPECT_EQ(reader.read(m, update), Status::kCorrupt);
    EXPECT_TRUE(reader.has_news());
    buffer.flip(kTopicEnvelopeWord + 1, 4);
    ASSERT_EQ(reader.read(m, update), Status::kOk);
    EXPECT_EQ(m.payload[0], 2u);
    EXPECT_FALSE(reader.has_news());

    buffer.words[kTopicGenerationWord] |= 1u;  // the writer mid-update: news to wait for
    EXPECT_TRUE(reader.has_news());
    EXPECT_FALSE(TopicReader{}.has_news());  // not attached
}

TEST_F(TopicFixture, WriterMidUpdateGivesNotReadyAfterBoundedRetries) {
    publish(1);
    buffer.words[kTopicGenerationWord] |= 1u;  // as if the writer were mid-update
    EXPECT_EQ(reader.read(m, update), Status::kNotReady);
    EXPECT_EQ(reader.stats().busy, 1u);
    EXPECT_EQ(reader.stats().retries, TopicReader::kMaxAttempts);
}

TEST_F(TopicFixture, WriterThatDiedMidUpdateRecoversOnReattach) {
    publish(1);
    buffer.words[kTopicGenerationWord] = 3;  // died after the odd store
    TopicWriter restarted;
    ASSERT_EQ(restarted.attach(buffer.window()), Status::kOk);
    const std::uint32_t payload[kPayload] = {7, 8, 9};
    ASSERT_EQ(restarted.publish(0x0301, payload, kPayload), Status::kOk);
    ASSERT_EQ(reader.read(m, update), Status::kOk);
    EXPECT_EQ(m.payload[0], 7u);
    EXPECT_EQ(update.generation % 2, 0u);
}

TEST_F(TopicFixture, EverySingleBitFlipIsNeverHandedOver) {
    publish(5);
    const std::vector<std::uint32_t> pristine = buffer.words;
    for (std::size_t word = 0; word < topic_words(kPayload); ++word) {
        for (unsigned bit = 0; bit < 32; ++bit) {
            buffer.words = pristine;
            TopicReader fresh;
            ASSERT_EQ(fresh.attach(buffer.window()), Status::kOk);
            buffer.flip(word, bit);
            const Status status = fresh.read(m, update);
            EXPECT_NE(status, Status::kOk) << "word " << word << " bit " << bit;
            if (word != kTopicGenerationWord) {
                EXPECT_EQ(status, Status::kCorrupt) << "word " << word << " bit " << bit;
            }
        }
    }
}

// A reader that verified the value once compares a re-read against it instead of
// computing the CRC again: a flip under an unchanged generation must still be caught,
// and the record read good again once it is restored.
TEST_F(TopicFixture, BitFlipAfterAGoodReadOfTheSameGenerationIsCaught) {
    publish(5);
    ASSERT_EQ(reader.read(m, update), Status::kOk);
    const std::vector<std::uint32_t> pristine = buffer.words;
    for (std::size_t word = kTopicEnvelopeWord; word < topic_words(kPayload); ++word) {
        for (unsigned bit = 0; bit < 32; ++bit) {
            buffer.flip(word, bit);
            EXPECT_EQ(reader.read(m, update), Status::kCorrupt)
                << "word " << word << " bit " << bit;
            buffer.words = pristine;
            ASSERT_EQ(reader.read(m, update), Status::kOk) << "word " << word << " bit " << bit;
            EXPECT_EQ(m.payload[0], 5u);
            EXPECT_EQ(m.payload[2], 7u);
            EXPECT_EQ(update.updates, 0u);
        }
    }
    EXPECT_EQ(reader.stats().corrupt, 32u * (topic_words(kPayload) - kTopicEnvelopeWord));
}

TEST_F(TopicFixture, GenerationWrapSkipsZeroAndCountsExactly) {
    buffer.words[kTopicGenerationWord] = 0xFFFFFFFCu;
    TopicWriter late;
    ASSERT_EQ(late.attach(buffer.window()), Status::kOk);
    const std::uint32_t payload[kPayload] = {1, 2, 3};
    ASSERT_EQ(late.publish(1, payload, kPayload), Status::kOk);  // 0xFFFFFFFE
    ASSERT_EQ(reader.read(m, update), Status::kOk);
    ASSERT_EQ(late.publish(1, payload, kPayload), Status::kOk);  // wraps to 2
    EXPECT_EQ(late.generation(), 2u);
    ASSERT_EQ(reader.read(m, update), Status::kOk);
    EXPECT_EQ(update.updates, 1u);
    EXPECT_EQ(update.missed, 0u);
    EXPECT_EQ(reader.stats().restarts, 0u);
}

TEST_F(TopicFixture, RejectsPayloadTooLongForTheRecord) {
    const std::uint32_t payload[kPayload + 1] = {};
    EXPECT_EQ(writer.publish(1, payload, kPayload + 1), Status::kInvalidArgument);
    EXPECT_EQ(reader.read(m, update), Status::kNotReady);
}

}  // namespace
}  // namespace mitpar::hal::messaging

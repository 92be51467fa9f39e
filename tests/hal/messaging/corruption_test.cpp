// Every single-bit corruption of a stored envelope is rejected and counted; gaps and
// duplicates in the sequence are reported.
#include <gtest/gtest.h>

#include "hal/messaging/ring.hpp"
#include "tests/hal/messaging/word_buffer.hpp"

namespace mitpar::hal::messaging {
namespace {

constexpr std::uint32_t kCapacity = 4;

// A ring holding one delivered message and one queued message of `length` words.
test::WordBuffer ring_with_queued_message(std::uint16_t length) {
    test::WordBuffer buffer(ring_words(kCapacity, kEnvelopeMaxPayloadWords));
    EXPECT_EQ(format_ring(buffer.window(), kCapacity, kEnvelopeMaxPayloadWords), Status::kOk);
    RingProducer producer;
    EXPECT_EQ(producer.attach(buffer.window()), Status::kOk);
    std::uint32_t payload[kEnvelopeMaxPayloadWords];
    for (std::uint32_t i = 0; i < kEnvelopeMaxPayloadWords; ++i) {
        payload[i] = 0xA5A50000u + i * 0x01010101u;
    }
    EXPECT_EQ(producer.push(0x0101, payload, 1), Status::kOk);
    EXPECT_EQ(producer.push(0x0202, payload, length), Status::kOk);
    return buffer;
}

class EveryBitFlip : public ::testing::TestWithParam<std::uint16_t> {};

TEST_P(EveryBitFlip, IsRejectedAndCounted) {
    const std::uint16_t length = GetParam();
    const test::WordBuffer pristine = ring_with_queued_message(length);
    const std::size_t slot_words = envelope_words(kEnvelopeMaxPayloadWords);
    const std::size_t second_slot = kRingControlWords + slot_words;
    unsigned cases = 0;
    for (std::size_t word = 0; word < envelope_words(length); ++word) {
        for (unsigned bit = 0; bit < 32; ++bit) {
            test::WordBuffer buffer = pristine;
            RingConsumer consumer;
            ASSERT_EQ(consumer.attach(buffer.window()), Status::kOk);
            Message m;
            ASSERT_EQ(consumer.pop(m), Status::kOk);  // the intact first message
            buffer.flip(second_slot + word, bit);
            ASSERT_EQ(consumer.pop(m), Status::kCorrupt) << "word " << word << " bit " << bit;
            EXPECT_EQ(consumer.stats().corrupt, 1u);
            EXPECT_EQ(consumer.stats().delivered, 1u);
            EXPECT_EQ(consumer.pop(m), Status::kNotReady);  // skipped, not stuck
            ++cases;
        }
    }
    EXPECT_EQ(cases, 32u * envelope_words(length));
}

TEST_P(EveryBitFlip, UntouchedCopyIsDelivered) {
    test::WordBuffer buffer = ring_with_queued_message(GetParam());
    RingConsumer consumer;
    ASSERT_EQ(consumer.attach(buffer.window()), Status::kOk);
    Message m;
    ASSERT_EQ(consumer.pop(m), Status::kOk);
    ASSERT_EQ(consumer.pop(m), Status::kOk);
    EXPECT_EQ(m.type, 0x0202);
    EXPECT_EQ(m.length, GetParam());
}

INSTANTIATE_TEST_SUITE_P(PayloadLengths, EveryBitFlip,
                         ::testing::Values<std::uint16_t>(0, 1, 7, kEnvelopeMaxPayloadWords));

// A consumer on a ring into which the test writes well-formed envelopes with any
// sequence, as a producer that lost messages (or repeats one) would.
struct SequenceChecks : ::testing::Test {
    static constexpr std::size_t kSlotWords = envelope_words(2);
    SequenceChecks() : buffer(ring_words(kCapacity, 2)) {
        EXPECT_EQ(format_ring(buffer.window(), kCapacity, 2), Status::kOk);
        EXPECT_EQ(consumer.attach(buffer.window()), Status::kOk);
    }
    void inject(std::uint16_t index, std::uint32_t sequence) {
        Message in;
        in.type = 9;
        in.length = 2;
        in.sequence = sequence;
        in.payload[0] = sequence;
        in.payload[1] = ~sequence;
        const std::size_t slot = index & (kCapacity - 1);
        ASSERT_EQ(write_envelope(
                      buffer.window().slice(kRingControlWords + slot * kSlotWords, kSlotWords), in),
                  Status::kOk);
        buffer.words[kRingHeadWord] = guard_index(static_cast<std::uint16_t>(index + 1));
    }
    test::WordBuffer buffer;
    RingConsumer consumer;
    Message m;
};

TEST_F(SequenceChecks, GapIsReportedAndTheMessageStillDelivered) {
    inject(0, 1);
    ASSERT_EQ(consumer.pop(m), Status::kOk);
    inject(1, 5);  // 2, 3 and 4 never arrived
    ASSERT_EQ(consumer.pop(m), Status::kOk);
    EXPECT_EQ(m.sequence, 5u);
    EXPECT_EQ(consumer.stats().gaps, 1u);
    EXPECT_EQ(consumer.stats().lost, 3u);
    inject(2, 6);
    ASSERT_EQ(consumer.pop(m), Status::kOk);
    EXPECT_EQ(consumer.stats().gaps, 1u);
}

TEST_F(SequenceChecks, DuplicateOrStaleMessageIsDropped) {
    inject(0, 10);
    ASSERT_EQ(consumer.pop(m), Status::kOk);
    inject(1, 10);  // the same message again
    EXPECT_EQ(consumer.pop(m), Status::kCorrupt);
    inject(2, 7);  // an older one
    EXPECT_EQ(consumer.pop(m), Status::kCorrupt);
    EXPECT_EQ(consumer.stats().duplicates, 2u);
    EXPECT_EQ(consumer.stats().delivered, 1u);
    inject(3, 11);
    ASSERT_EQ(consumer.pop(m), Status::kOk);
    EXPECT_EQ(m.sequence, 11u);
    EXPECT_EQ(consumer.stats().gaps, 0u);
}

}  // namespace
}  // namespace mitpar::hal::messaging

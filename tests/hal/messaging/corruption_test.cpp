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
    test::WordBuffer buffer(ring_words(kCapacity, kMaxPayloadWords));
    EXPECT_EQ(format_ring(buffer.window(), kCapacity, kMaxPayloadWords), Status::kOk);
    RingProducer producer;
    EXPECT_EQ(producer.attach(buffer.window()), Status::kOk);
    std::uint32_t payload[kMaxPayloadWords];
    for (std::uint32_t i = 0; i < kMaxPayloadWords; ++i) {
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
    const std::size_t slot_words = envelope_words(kMaxPayloadWords);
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
                         ::testing::Values<std::uint16_t>(0, 1, 7, kMaxPayloadWords));

// Writes a well-formed envelope with any sequence straight into slot `index` and
// publishes it, as a producer that lost messages (or repeats one) would.
void inject(test::WordBuffer& buffer, std::uint16_t index, std::uint32_t sequence) {
    const std::size_t slot_words = envelope_words(2);
    const std::uint32_t payload[2] = {sequence, ~sequence};
    Message m;
    m.type = 9;
    m.length = 2;
    m.sequence = sequence;
    m.payload[0] = payload[0];
    m.payload[1] = payload[1];
    const std::size_t slot = index & (kCapacity - 1);
    ASSERT_EQ(
        write_envelope(buffer.window().slice(kRingControlWords + slot * slot_words, slot_words), m),
        Status::kOk);
    buffer.words[kRingHeadWord] = guard_index(static_cast<std::uint16_t>(index + 1));
}

TEST(SequenceChecks, GapIsReportedAndTheMessageStillDelivered) {
    test::WordBuffer buffer(ring_words(kCapacity, 2));
    ASSERT_EQ(format_ring(buffer.window(), kCapacity, 2), Status::kOk);
    RingConsumer consumer;
    ASSERT_EQ(consumer.attach(buffer.window()), Status::kOk);
    Message m;
    inject(buffer, 0, 1);
    ASSERT_EQ(consumer.pop(m), Status::kOk);
    inject(buffer, 1, 5);  // 2, 3 and 4 never arrived
    ASSERT_EQ(consumer.pop(m), Status::kOk);
    EXPECT_EQ(m.sequence, 5u);
    EXPECT_EQ(consumer.stats().gaps, 1u);
    EXPECT_EQ(consumer.stats().lost, 3u);
    inject(buffer, 2, 6);
    ASSERT_EQ(consumer.pop(m), Status::kOk);
    EXPECT_EQ(consumer.stats().gaps, 1u);
}

TEST(SequenceChecks, DuplicateOrStaleMessageIsDropped) {
    test::WordBuffer buffer(ring_words(kCapacity, 2));
    ASSERT_EQ(format_ring(buffer.window(), kCapacity, 2), Status::kOk);
    RingConsumer consumer;
    ASSERT_EQ(consumer.attach(buffer.window()), Status::kOk);
    Message m;
    inject(buffer, 0, 10);
    ASSERT_EQ(consumer.pop(m), Status::kOk);
    inject(buffer, 1, 10);  // the same message again
    EXPECT_EQ(consumer.pop(m), Status::kCorrupt);
    inject(buffer, 2, 7);  // an older one
    EXPECT_EQ(consumer.pop(m), Status::kCorrupt);
    EXPECT_EQ(consumer.stats().duplicates, 2u);
    EXPECT_EQ(consumer.stats().delivered, 1u);
    inject(buffer, 3, 11);
    ASSERT_EQ(consumer.pop(m), Status::kOk);
    EXPECT_EQ(m.sequence, 11u);
    EXPECT_EQ(consumer.stats().gaps, 0u);
}

}  // namespace
}  // namespace mitpar::hal::messaging

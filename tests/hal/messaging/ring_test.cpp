#include "hal/messaging/ring.hpp"

#include <gtest/gtest.h>

#include "tests/hal/messaging/word_buffer.hpp"

namespace mitpar::hal::messaging {
namespace {

constexpr std::uint32_t kCapacity = 8;
constexpr std::size_t kPayload = 4;

struct RingFixture : ::testing::Test {
    RingFixture() : buffer(ring_words(kCapacity, kPayload)) {
        EXPECT_EQ(format_ring(buffer.window(), kCapacity, kPayload), Status::kOk);
        EXPECT_EQ(producer.attach(buffer.window()), Status::kOk);
        EXPECT_EQ(consumer.attach(buffer.window()), Status::kOk);
    }
    Status push_numbered(std::uint32_t n) {
        const std::uint32_t payload[kPayload] = {n, ~n, n * 3, n + 7};
        return producer.push(static_cast<std::uint16_t>(n & 0xFF), payload, kPayload);
    }
    void expect_numbered(const Message& m, std::uint32_t n) {
        EXPECT_EQ(m.type, n & 0xFF);
        ASSERT_EQ(m.length, kPayload);
        EXPECT_EQ(m.payload[0], n);
        EXPECT_EQ(m.payload[1], ~n);
        EXPECT_EQ(m.payload[2], n * 3);
        EXPECT_EQ(m.payload[3], n + 7);
    }
    test::WordBuffer buffer;
    RingProducer producer;
    RingConsumer consumer;
};

TEST_F(RingFixture, EmptyRingIsNotReady) {
    Message m;
    EXPECT_EQ(consumer.pop(m), Status::kNotReady);
    EXPECT_EQ(consumer.stats().delivered, 0u);
}

TEST_F(RingFixture, FullRingIsReportedAndQueuedMessagesSurvive) {
    for (std::uint32_t n = 1; n <= kCapacity; ++n) {
        ASSERT_EQ(push_numbered(n), Status::kOk) << n;
    }
    EXPECT_EQ(producer.free_slots(), 0u);
    EXPECT_EQ(push_numbered(100), Status::kOverflow);
    EXPECT_EQ(push_numbered(101), Status::kOverflow);
    EXPECT_EQ(producer.stats().overflows, 2u);
    EXPECT_EQ(producer.stats().sent, kCapacity);

    Message m;
    for (std::uint32_t n = 1; n <= kCapacity; ++n) {
        ASSERT_EQ(consumer.pop(m), Status::kOk) << n;
        EXPECT_EQ(m.sequence, n);
        expect_numbered(m, n);
    }
    EXPECT_EQ(consumer.pop(m), Status::kNotReady);
    EXPECT_EQ(consumer.stats().corrupt + consumer.stats().gaps + consumer.stats().duplicates, 0u);
    // Space freed by the consumer is usable again.
    EXPECT_EQ(push_numbered(9), Status::kOk);
    ASSERT_EQ(consumer.pop(m), Status::kOk);
    EXPECT_EQ(m.sequence, kCapacity + 1);
}

TEST_F(RingFixture, RejectsPayloadLongerThanSlots) {
    const std::uint32_t payload[kPayload + 1] = {};
    EXPECT_EQ(producer.push(1, payload, kPayload + 1), Status::kInvalidArgument);
    EXPECT_EQ(producer.stats().sent, 0u);
}

TEST_F(RingFixture, TornHeadIsRetriedNotTrusted) {
    ASSERT_EQ(push_numbered(1), Status::kOk);
    const std::uint32_t good = buffer.words[kRingHeadWord];
    buffer.words[kRingHeadWord] = (good & 0xFFFFu) | 0x12340000u;  // halves disagree
    Message m;
    EXPECT_EQ(consumer.pop(m), Status::kNotReady);
    EXPECT_EQ(consumer.stats().torn_head_reads, 1u);
    buffer.words[kRingHeadWord] = good;
    ASSERT_EQ(consumer.pop(m), Status::kOk);
    expect_numbered(m, 1);
}

TEST_F(RingFixture, HeadTooFarAheadIsCorruptAndConsumesNothing) {
    buffer.words[kRingHeadWord] = guard_index(kCapacity + 1);
    Message m;
    EXPECT_EQ(consumer.pop(m), Status::kCorrupt);
    EXPECT_EQ(consumer.stats().bad_head, 1u);
    EXPECT_EQ(consumer.stats().delivered, 0u);
    std::uint16_t tail = 0;
    ASSERT_TRUE(unguard_index(buffer.words[kRingTailWord], tail));
    EXPECT_EQ(tail, 0);
}

TEST_F(RingFixture, TornTailLeavesProducerWithTheOlderTail) {
    for (std::uint32_t n = 1; n <= kCapacity; ++n) {
        ASSERT_EQ(push_numbered(n), Status::kOk);
    }
    Message m;
    ASSERT_EQ(consumer.pop(m), Status::kOk);
    buffer.words[kRingTailWord] ^= 0x00010000u;  // tear it
    EXPECT_EQ(push_numbered(50), Status::kOverflow);
    EXPECT_EQ(producer.stats().torn_tail_reads, 1u);
    buffer.words[kRingTailWord] = guard_index(1);
    EXPECT_EQ(push_numbered(9), Status::kOk);
}

TEST_F(RingFixture, TailBeyondHeadIsCorrupt) {
    for (std::uint32_t n = 1; n <= kCapacity; ++n) {
        ASSERT_EQ(push_numbered(n), Status::kOk);
    }
    buffer.words[kRingTailWord] = guard_index(kCapacity + 3);
    EXPECT_EQ(push_numbered(50), Status::kCorrupt);
    EXPECT_EQ(producer.stats().bad_tail, 1u);
}

TEST_F(RingFixture, RestartedProducerContinuesTheSequence) {
    ASSERT_EQ(push_numbered(1), Status::kOk);
    ASSERT_EQ(push_numbered(2), Status::kOk);
    RingProducer restarted;
    ASSERT_EQ(restarted.attach(buffer.window()), Status::kOk);
    EXPECT_EQ(restarted.next_sequence(), 3u);
    const std::uint32_t payload[1] = {42};
    ASSERT_EQ(restarted.push(3, payload, 1), Status::kOk);
    Message m;
    for (std::uint32_t n = 1; n <= 3; ++n) {
        ASSERT_EQ(consumer.pop(m), Status::kOk);
        EXPECT_EQ(m.sequence, n);
    }
    EXPECT_EQ(consumer.stats().gaps + consumer.stats().duplicates, 0u);
}

TEST_F(RingFixture, RestartedConsumerContinuesWhereItStopped) {
    for (std::uint32_t n = 1; n <= 4; ++n) {
        ASSERT_EQ(push_numbered(n), Status::kOk);
    }
    Message m;
    ASSERT_EQ(consumer.pop(m), Status::kOk);
    ASSERT_EQ(consumer.pop(m), Status::kOk);
    RingConsumer restarted;
    ASSERT_EQ(restarted.attach(buffer.window()), Status::kOk);
    EXPECT_EQ(restarted.pending(), 2u);
    ASSERT_EQ(restarted.pop(m), Status::kOk);
    expect_numbered(m, 3);
    ASSERT_EQ(restarted.pop(m), Status::kOk);
    expect_numbered(m, 4);
    EXPECT_EQ(restarted.stats().gaps + restarted.stats().duplicates, 0u);
}

// Found by tests/fuzz/hal/messaging/ring_fuzz.cpp (input 00 00 06 01 00 00 01 01 ff fc 02
// 01 02 06: a one-slot ring, a push, the consumer restarted, a pop): the slot before tail
// of a full ring holds the newest message, not the last one consumed.
TEST(Ring, AConsumerRestartedOnAFullRingDeliversEveryWaitingMessage) {
    for (const std::uint32_t capacity : {1u, 4u}) {
        test::WordBuffer buffer(ring_words(capacity, 1));
        ASSERT_EQ(format_ring(buffer.window(), capacity, 1), Status::kOk);
        RingProducer producer;
        RingConsumer consumer;
        ASSERT_EQ(producer.attach(buffer.window()), Status::kOk);
        ASSERT_EQ(consumer.attach(buffer.window()), Status::kOk);
        for (std::uint32_t n = 0; n < capacity; ++n) {
            const std::uint32_t payload = 0xFFFC0201u + n;
            ASSERT_EQ(producer.push(1, &payload, 1), Status::kOk);
        }
        ASSERT_EQ(consumer.attach(buffer.window()), Status::kOk);
        Message m;
        for (std::uint32_t n = 0; n < capacity; ++n) {
            ASSERT_EQ(consumer.pop(m), Status::kOk) << "capacity " << capacity << ", message " << n;
            EXPECT_EQ(m.payload[0], 0xFFFC0201u + n);
            EXPECT_EQ(m.sequence, n + 1);
        }
        EXPECT_EQ(consumer.pop(m), Status::kNotReady);
        EXPECT_EQ(consumer.stats().duplicates, 0u);
        EXPECT_EQ(consumer.stats().delivered, capacity);
    }
}

TEST_F(RingFixture, DrainIsBoundedByItsBudget) {
    for (std::uint32_t n = 1; n <= 6; ++n) {
        ASSERT_EQ(push_numbered(n), Status::kOk);
    }
    std::uint32_t seen = 0;
    EXPECT_EQ(consumer.drain([&](const Message& m) { expect_numbered(m, ++seen); }, 4), 4u);
    EXPECT_EQ(consumer.drain([&](const Message& m) { expect_numbered(m, ++seen); }, 4), 2u);
    EXPECT_EQ(seen, 6u);
}

TEST(Ring, FormatRefusesBadGeometry) {
    test::WordBuffer buffer(ring_words(8, 4));
    EXPECT_EQ(format_ring(buffer.window(), 6, 4), Status::kInvalidArgument);
    EXPECT_EQ(format_ring(buffer.window(), 0, 4), Status::kInvalidArgument);
    EXPECT_EQ(format_ring(buffer.window(), 8, kEnvelopeMaxPayloadWords + 1),
              Status::kInvalidArgument);
    EXPECT_EQ(format_ring(buffer.window(), 16, 4), Status::kOverflow);
    EXPECT_EQ(format_ring(buffer.window(), 8, 4), Status::kOk);
}

TEST(Ring, AttachRejectsUnformattedOrTruncatedWindows) {
    test::WordBuffer buffer(ring_words(8, 4));
    RingConsumer consumer;
    EXPECT_EQ(consumer.attach(buffer.window()), Status::kCorrupt);  // 0xDEADBEEF geometry
    ASSERT_EQ(format_ring(buffer.window(), 8, 4), Status::kOk);
    EXPECT_EQ(consumer.attach(buffer.window().slice(0, ring_words(8, 4) - 1)), Status::kCorrupt);
    RingProducer producer;
    Message m;
    EXPECT_EQ(consumer.pop(m), Status::kNotReady);
    EXPECT_EQ(producer.push(1, nullptr, 0), Status::kNotReady);
}

}  // namespace
}  // namespace mitpar::hal::messaging

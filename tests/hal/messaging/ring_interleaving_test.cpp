// 10^6 messages through a small ring under a seeded random interleaving of producer
// and consumer bursts: nothing lost, duplicated or reordered; full reported exactly
// when the ring is full.
#include <gtest/gtest.h>

#include <random>

#include "hal/messaging/ring.hpp"
#include "tests/hal/messaging/word_buffer.hpp"

namespace mitpar::hal::messaging {
namespace {

constexpr std::uint32_t kCapacity = 16;
constexpr std::size_t kMaxPayload = 6;
constexpr std::uint32_t kMessages = 1'000'000;

// Message n's content, reproducible on the consumer side from n alone.
std::uint32_t mix(std::uint32_t n) {
    n ^= n >> 16;
    n *= 0x7FEB352Du;
    n ^= n >> 15;
    return n;
}
std::uint16_t length_of(std::uint32_t n) {
    return static_cast<std::uint16_t>(mix(n) % (kMaxPayload + 1));
}
std::uint32_t word_of(std::uint32_t n, std::size_t i) {
    return mix(n + 0x9E3779B9u * static_cast<std::uint32_t>(i + 1));
}

TEST(RingInterleaving, MillionMessagesArriveExactlyOnceInOrder) {
    test::WordBuffer buffer(ring_words(kCapacity, kMaxPayload));
    ASSERT_EQ(format_ring(buffer.window(), kCapacity, kMaxPayload), Status::kOk);
    RingProducer producer;
    RingConsumer consumer;
    ASSERT_EQ(producer.attach(buffer.window()), Status::kOk);
    ASSERT_EQ(consumer.attach(buffer.window()), Status::kOk);

    std::mt19937 rng(20240611u);
    std::uniform_int_distribution<int> burst(1, 2 * kCapacity);
    std::uint32_t sent = 0;
    std::uint32_t received = 0;
    std::uint32_t overflows = 0;
    std::uint32_t payload[kMaxPayload];
    Message m;
    while (received < kMessages) {
        const bool produce = (rng() & 1u) != 0;
        const int steps = burst(rng);
        for (int s = 0; s < steps; ++s) {
            if (produce && sent < kMessages) {
                const std::uint32_t n = sent + 1;
                const std::uint16_t length = length_of(n);
                for (std::size_t i = 0; i < length; ++i) {
                    payload[i] = word_of(n, i);
                }
                const bool full = sent - received == kCapacity;
                const Status status = producer.push(static_cast<std::uint16_t>(n), payload, length);
                if (full) {
                    ASSERT_EQ(status, Status::kOverflow) << "message " << n;
                    ++overflows;
                } else {
                    ASSERT_EQ(status, Status::kOk) << "message " << n;
                    ++sent;
                }
            } else if (!produce) {
                const Status status = consumer.pop(m);
                if (sent == received) {
                    ASSERT_EQ(status, Status::kNotReady);
                    continue;
                }
                ASSERT_EQ(status, Status::kOk) << "after " << received;
                const std::uint32_t n = ++received;
                ASSERT_EQ(m.sequence, n);
                ASSERT_EQ(m.type, static_cast<std::uint16_t>(n));
                ASSERT_EQ(m.length, length_of(n));
                for (std::size_t i = 0; i < m.length; ++i) {
                    ASSERT_EQ(m.payload[i], word_of(n, i)) << "message " << n << " word " << i;
                }
            }
        }
    }
    EXPECT_EQ(consumer.pop(m), Status::kNotReady);
    EXPECT_EQ(consumer.stats().delivered, kMessages);
    EXPECT_EQ(consumer.stats().corrupt, 0u);
    EXPECT_EQ(consumer.stats().gaps, 0u);
    EXPECT_EQ(consumer.stats().duplicates, 0u);
    EXPECT_EQ(producer.stats().sent, kMessages);
    EXPECT_EQ(producer.stats().overflows, overflows);
    EXPECT_GT(overflows, 0u);  // the interleaving did drive the ring full
}

}  // namespace
}  // namespace mitpar::hal::messaging

#include "hal/messaging/channel.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "tests/hal/messaging/fake_mailbox.hpp"
#include "tests/hal/messaging/word_buffer.hpp"

namespace mitpar::hal::messaging {
namespace {

constexpr std::uint32_t kCapacity = 8;
constexpr std::size_t kPayload = 2;
constexpr unsigned kBudget = 16;

struct Received {
    std::vector<std::uint32_t> values;
    static void handle(void* context, const Message& m) {
        static_cast<Received*>(context)->values.push_back(m.payload[0]);
    }
};

// force_io sends into a ring in the learner's DPRAM and rings the learner.
struct ChannelFixture : ::testing::Test {
    ChannelFixture() : dpram(ring_words(kCapacity, kPayload)) {
        EXPECT_EQ(format_ring(dpram.window(), kCapacity, kPayload), Status::kOk);
        endpoint.listen(bus.port(BoardId::kLearner));
        EXPECT_EQ(endpoint.add_channel(dpram.window(), &Received::handle, &received), Status::kOk);
        EXPECT_EQ(sender.attach(dpram.window(), &bus.port(BoardId::kForceIo), BoardId::kLearner),
                  Status::kOk);
    }
    Status send(std::uint32_t value) {
        const std::uint32_t payload[kPayload] = {value, ~value};
        return sender.send(0x0201, payload, kPayload);
    }
    test::FakeMailboxBus bus;
    test::WordBuffer dpram;
    ReceiveEndpoint endpoint;
    Sender sender;
    Received received;
};

TEST_F(ChannelFixture, DoorbellWakesTheReceiver) {
    ASSERT_EQ(send(1), Status::kOk);
    EXPECT_EQ(endpoint.doorbells(), 1u);
    EXPECT_EQ(endpoint.on_wake(kBudget), 1u);
    EXPECT_EQ(received.values, std::vector<std::uint32_t>{1});
    EXPECT_EQ(endpoint.on_wake(kBudget), 0u);  // no new doorbell, nothing to do
}

TEST_F(ChannelFixture, DroppedDoorbellsDelayButLoseNothing) {
    bus.drop_randomly(0.3, 77u);
    constexpr std::uint32_t kMessages = 20'000;
    constexpr std::uint32_t kSendsPerTick = 5;
    unsigned by_tick = 0;
    unsigned delayed = 0;
    for (std::uint32_t n = 1; n <= kMessages; ++n) {
        ASSERT_EQ(send(n), Status::kOk) << n;
        endpoint.on_wake(kBudget);
        if (bus.last_dropped()) {
            // The doorbell was lost: the message waits for the tick.
            EXPECT_TRUE(received.values.empty() || received.values.back() < n);
            ++delayed;
        } else {
            ASSERT_FALSE(received.values.empty());
            EXPECT_EQ(received.values.back(), n);
        }
        if (n % kSendsPerTick == 0) {
            by_tick += endpoint.on_tick(kBudget);
            ASSERT_EQ(received.values.size(), n);
        }
    }
    by_tick += endpoint.on_tick(kBudget);
    ASSERT_EQ(received.values.size(), kMessages);
    for (std::uint32_t n = 1; n <= kMessages; ++n) {
        ASSERT_EQ(received.values[n - 1], n);
    }
    EXPECT_GT(bus.dropped(), 0u);
    EXPECT_EQ(delayed, bus.dropped());
    EXPECT_GT(by_tick, 0u);
    const ConsumerStats& stats = endpoint.channel(0).stats();
    EXPECT_EQ(stats.delivered, kMessages);
    EXPECT_EQ(stats.gaps + stats.duplicates + stats.corrupt, 0u);
}

TEST_F(ChannelFixture, FailedDoorbellIsCountedAndTheTickDelivers) {
    bus.fail_next(1);
    EXPECT_EQ(send(5), Status::kOk);
    EXPECT_EQ(sender.doorbell_failures(), 1u);
    EXPECT_EQ(endpoint.on_wake(kBudget), 0u);
    EXPECT_EQ(endpoint.on_tick(kBudget), 1u);
    EXPECT_EQ(received.values, std::vector<std::uint32_t>{5});
}

TEST_F(ChannelFixture, FullRingRingsNoDoorbell) {
    for (std::uint32_t n = 1; n <= kCapacity; ++n) {
        ASSERT_EQ(send(n), Status::kOk);
    }
    const unsigned rung = bus.rung();
    EXPECT_EQ(send(99), Status::kOverflow);
    EXPECT_EQ(bus.rung(), rung);
    EXPECT_EQ(endpoint.on_tick(kBudget), kCapacity);
}

TEST(ReceiveEndpoint, OneDoorbellServesEveryRingOfTheBoard) {
    test::FakeMailboxBus bus;
    test::WordBuffer from_force(ring_words(kCapacity, kPayload));
    test::WordBuffer from_servo(ring_words(kCapacity, kPayload));
    ASSERT_EQ(format_ring(from_force.window(), kCapacity, kPayload), Status::kOk);
    ASSERT_EQ(format_ring(from_servo.window(), kCapacity, kPayload), Status::kOk);
    ReceiveEndpoint endpoint;
    endpoint.listen(bus.port(BoardId::kLearner));
    Received force;
    Received servo;
    ASSERT_EQ(endpoint.add_channel(from_force.window(), &Received::handle, &force), Status::kOk);
    ASSERT_EQ(endpoint.add_channel(from_servo.window(), &Received::handle, &servo), Status::kOk);
    EXPECT_EQ(endpoint.add_channel(from_servo.window(), nullptr, nullptr),
              Status::kInvalidArgument);
    Sender force_sender;
    Sender servo_sender;
    ASSERT_EQ(
        force_sender.attach(from_force.window(), &bus.port(BoardId::kForceIo), BoardId::kLearner),
        Status::kOk);
    ASSERT_EQ(
        servo_sender.attach(from_servo.window(), &bus.port(BoardId::kServo), BoardId::kLearner),
        Status::kOk);
    const std::uint32_t a[kPayload] = {11, 0};
    const std::uint32_t b[kPayload] = {22, 0};
    ASSERT_EQ(force_sender.send(1, a, kPayload), Status::kOk);
    ASSERT_EQ(servo_sender.send(1, b, kPayload), Status::kOk);
    EXPECT_EQ(endpoint.on_wake(kBudget), 2u);
    EXPECT_EQ(force.values, std::vector<std::uint32_t>{11});
    EXPECT_EQ(servo.values, std::vector<std::uint32_t>{22});
}

TEST(Sender, PollOnlyChannelNeedsNoMailbox) {
    test::WordBuffer memory_board(ring_words(kCapacity, kPayload));
    ASSERT_EQ(format_ring(memory_board.window(), kCapacity, kPayload), Status::kOk);
    Sender sender;
    ASSERT_EQ(sender.attach(memory_board.window(), nullptr, BoardId::kLearner), Status::kOk);
    const std::uint32_t payload[kPayload] = {3, 4};
    EXPECT_EQ(sender.send(1, payload, kPayload), Status::kOk);
    EXPECT_EQ(sender.ring().stats().sent, 1u);
}

}  // namespace
}  // namespace mitpar::hal::messaging

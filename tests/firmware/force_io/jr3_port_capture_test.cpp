#include "firmware/force_io/jr3_port_capture.hpp"

#include <gtest/gtest.h>

#include <deque>
#include <vector>

#include "tests/firmware/force_io/simulated_jr3.hpp"

namespace mitpar::firmware::force_io {
namespace {

// A handshake port holding the words the "sensor" has sent and not yet been read.
class FakePort final : public hal::ParallelInput {
  public:
    hal::Status read_word(std::uint16_t& word) override {
        if (words_.empty()) {
            return hal::Status::kNotReady;
        }
        word = words_.front();
        words_.pop_front();
        return hal::Status::kOk;
    }
    hal::Status on_word(void (*handler)(void* context), void* context) override {
        handler_ = handler;
        context_ = context;
        return hal::Status::kOk;
    }
    void send_scan(Jr3Encoder& encoder, const RawCounts& raw) {
        std::array<std::uint16_t, kWordsPerScan> words{};
        encoder.scan(raw, kChannelExcitation, 0, words);
        words_.insert(words_.end(), words.begin(), words.end());
    }
    void interrupt() { handler_(context_); }
    bool attached() const { return handler_ != nullptr; }

  private:
    std::deque<std::uint16_t> words_;
    void (*handler_)(void*) = nullptr;
    void* context_ = nullptr;
};

TEST(WordRing, KeepsOrderAndCountsOverrunsWhenFull) {
    WordRing<4> ring;
    for (std::uint16_t w = 1; w <= 5; ++w) {
        EXPECT_EQ(ring.push(w), w <= 4);
    }
    EXPECT_EQ(ring.overruns(), 1U);
    std::uint16_t word = 0;
    for (std::uint16_t w = 1; w <= 4; ++w) {
        ASSERT_TRUE(ring.pop(word));
        EXPECT_EQ(word, w);
    }
    EXPECT_FALSE(ring.pop(word));
}

TEST(WordRing, PopUpToTakesTheOldestWordsInOrderAcrossTheWrap) {
    WordRing<4> ring;
    std::vector<std::uint16_t> taken;
    const auto take = [&](std::uint16_t w) { taken.push_back(w); };
    EXPECT_EQ(ring.pop_up_to(3, take), 0U);  // empty
    for (std::uint16_t w = 1; w <= 3; ++w) {
        ASSERT_TRUE(ring.push(w));
    }
    EXPECT_EQ(ring.pop_up_to(2, take), 2U);  // the limit holds
    for (std::uint16_t w = 4; w <= 6; ++w) {
        ASSERT_TRUE(ring.push(w));  // 4 and 5 wrap past the end
    }
    EXPECT_EQ(ring.pop_up_to(10, take), 4U);  // all that wait, no more
    EXPECT_EQ(taken, (std::vector<std::uint16_t>{1, 2, 3, 4, 5, 6}));
    std::uint16_t word = 0;
    EXPECT_FALSE(ring.pop(word));
    ASSERT_TRUE(ring.push(7));  // the tail it left is where pop goes on
    ASSERT_TRUE(ring.pop(word));
    EXPECT_EQ(word, 7U);
}

TEST(Jr3PortCapture, InterruptFillsTheRingAndDrainFeedsTheService) {
    FakePort port;
    Jr3PortCapture capture(port);
    ASSERT_EQ(capture.attach(), hal::Status::kOk);
    ASSERT_TRUE(port.attached());
    ForceIoService service;
    service.start(0);
    Jr3Encoder encoder;
    const Wrench contact{1.0F, 0.0F, -2.0F, 0.0F, 0.5F, 0.0F};
    port.send_scan(encoder, testing::counts_for(contact));
    port.send_scan(encoder, testing::counts_for(contact));
    port.interrupt();
    // Bounded: half a scan per pass leaves the rest for the next pass.
    capture.drain(service, 1000, kWordsPerScan / 2);
    EXPECT_EQ(service.stream_counters().samples, 0U);
    const StepResult step = capture.drain(service, 1000, 3 * kWordsPerScan);
    EXPECT_TRUE(step.sample);
    EXPECT_FALSE(step.abort);
    EXPECT_EQ(service.stream_counters().samples, 2U);
    EXPECT_NEAR(service.forces()[index(WrenchComponent::kFz)], -2.0F, testing::kQuantum);
    EXPECT_EQ(capture.overruns(), 0U);
}

TEST(Jr3PortCapture, DrainReportsASilentSensor) {
    FakePort port;
    Jr3PortCapture capture(port);
    ForceIoService service;
    service.start(0);
    const hal::Microseconds limit =
        service.config().frame_period * service.config().disconnect_frames;
    EXPECT_FALSE(capture.drain(service, limit, 16).abort);
    EXPECT_EQ(capture.drain(service, limit + 1, 16).abort.reason, AbortReason::kDisconnected);
}

}  // namespace
}  // namespace mitpar::firmware::force_io

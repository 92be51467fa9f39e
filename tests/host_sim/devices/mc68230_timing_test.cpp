// The timer advances in closed form and predicts its next zero detect; both must agree
// with clocking the model one CLK cycle at a time.
#include <gtest/gtest.h>

#include <cstdint>

#include "board/mvme340/board_table.hpp"
#include "host_sim/devices/mc68230_model.hpp"
#include "host_sim/devices/model_bus.hpp"

namespace mitpar::devices {
namespace {

namespace pit = board::mvme340;

constexpr std::uint32_t kBase = 0x1000;

struct Pit {
    Pit() { bus.map(kBase, pit::kWindowSize, model); }
    void set(unsigned reg, std::uint8_t v) { bus.write8(kBase + pit::kLane.offset_of(reg), v); }
    void start(std::uint32_t cpr, std::uint8_t extra_tcr) {
        set(pit::reg::kCprh, static_cast<std::uint8_t>(cpr >> 16));
        set(pit::reg::kCprm, static_cast<std::uint8_t>(cpr >> 8));
        set(pit::reg::kCprl, static_cast<std::uint8_t>(cpr));
        set(pit::reg::kTcr,
            static_cast<std::uint8_t>(pit::kTcrToutVectored | extra_tcr | pit::kTcrEnable));
    }
    ModelBus bus;
    Mc68230Model model;
};

TEST(Mc68230Timing, OneBigAdvanceEqualsManySingleClocks) {
    for (const std::uint8_t mode : {std::uint8_t{0}, pit::kTcrRollOver}) {
        Pit stepped;
        Pit jumped;
        stepped.start(7, mode);
        jumped.start(7, mode);
        const std::uint64_t chunks[] = {1, 31, 32, 33, 250, 1000, 4097};
        for (const std::uint64_t chunk : chunks) {
            for (std::uint64_t i = 0; i < chunk; ++i) {
                stepped.model.advance(1);
            }
            jumped.model.advance(chunk);
            ASSERT_EQ(stepped.model.counter(), jumped.model.counter()) << "chunk " << chunk;
            ASSERT_EQ(stepped.model.zero_detects(), jumped.model.zero_detects());
            ASSERT_EQ(stepped.model.timer_irq_asserted(), jumped.model.timer_irq_asserted());
        }
    }
}

TEST(Mc68230Timing, PredictedZeroDetectIsExact) {
    Pit p;
    EXPECT_EQ(p.model.clocks_to_zero_detect(), Mc68230Model::kNever);
    p.start(249, 0);  // 1 ms at 8 MHz: (249 + 1) * 32 clocks
    std::uint64_t elapsed = 0;
    for (int period = 0; period < 3; ++period) {
        const std::uint64_t due = p.model.clocks_to_zero_detect();
        ASSERT_GT(due, 1u);
        p.model.advance(due - 1);
        EXPECT_EQ(p.model.zero_detects(), static_cast<std::uint64_t>(period));
        p.model.advance(1);
        elapsed += due;
        EXPECT_EQ(p.model.zero_detects(), static_cast<std::uint64_t>(period + 1));
        p.set(pit::reg::kTsr, pit::kTsrZeroDetect);
    }
    EXPECT_EQ(elapsed, 3u * 250u * pit::kPrescaler);
}

TEST(Mc68230Timing, StrobePredictionFollowsTheWordInterval) {
    Pit p;
    p.set(pit::reg::kPgcr, pit::kPgcrMode16Bit | pit::kPgcrH12Enable);
    p.set(pit::reg::kPacr, pit::kPcrH2Interlocked | pit::kPcrH1ServiceRequest);
    EXPECT_EQ(p.model.clocks_to_word_strobe(), Mc68230Model::kNever);  // nothing to send
    p.model.set_word_interval(100);
    p.model.push_word(0x1234);
    p.model.push_word(0x5678);
    EXPECT_EQ(p.model.clocks_to_word_strobe(), 1u);
    p.model.advance(1);
    EXPECT_EQ(p.model.clocks_to_word_strobe(), Mc68230Model::kNever);  // latch full
    p.bus.read8(kBase + pit::kLane.offset_of(pit::reg::kPadr));
    p.bus.read8(kBase + pit::kLane.offset_of(pit::reg::kPbdr));
    EXPECT_EQ(p.model.clocks_to_word_strobe(), 100u);
    p.model.advance(99);
    EXPECT_EQ(p.model.words_waiting(), 1u);
    p.model.advance(1);
    EXPECT_EQ(p.model.words_waiting(), 0u);
}

}  // namespace
}  // namespace mitpar::devices

// The timer advances in closed form and predicts its next zero detect; both must agree
// with clocking the model one CLK cycle at a time. The request lines follow the requests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

#include "board/mvme340/board_table.hpp"
#include "host_sim/devices/mc68230_model.hpp"
#include "host_sim/devices/model_bus.hpp"

namespace mitpar::devices {
namespace {

namespace pit = board::mvme340;

constexpr std::uint32_t kBase = 0x1000;

struct Pit {
    Pit() {
        bus.map(kBase, pit::kWindowSize, model);
        model.connect_timer_irq(lines, 0);
        model.connect_port_irq(lines, 1);
    }
    // What the request lines should show: bit 0 the timer's, bit 1 the port's.
    std::uint32_t asserted() const {
        return (model.timer_irq_asserted() ? 1U : 0U) | (model.port_irq_asserted() ? 2U : 0U);
    }
    void set(unsigned reg, std::uint8_t v) { bus.write8(kBase + pit::kLane.offset_of(reg), v); }
    void start(std::uint32_t cpr, std::uint8_t extra_tcr) {
        set(pit::reg::kCprh, static_cast<std::uint8_t>(cpr >> 16));
        set(pit::reg::kCprm, static_cast<std::uint8_t>(cpr >> 8));
        set(pit::reg::kCprl, static_cast<std::uint8_t>(cpr));
        set(pit::reg::kTcr,
            static_cast<std::uint8_t>(pit::kTcrToutVectored | extra_tcr | pit::kTcrEnable));
    }
    std::uint32_t lines = 0;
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

// Interval 0: the sender answers H2 at once, so a CPU that polls PSR after each word takes
// a whole burst in one go, with no time passing and the request up until the last word.
TEST(Mc68230Timing, AnAtOnceSenderRefillsTheLatchAsTheReadFreesIt) {
    Pit p;
    p.set(pit::reg::kPgcr, pit::kPgcrMode16Bit | pit::kPgcrH12Enable);
    p.set(pit::reg::kPsrr, pit::kPsrrPirqPiack);
    p.set(pit::reg::kPacr, pit::kPcrH2Interlocked | pit::kPcrH1ServiceRequest);
    p.model.set_word_interval(0);
    const auto read = [&](unsigned reg) { return p.bus.read8(kBase + pit::kLane.offset_of(reg)); };
    const std::uint16_t sent[] = {0x1234, 0x5678, 0x9ABC};
    for (const std::uint16_t word : sent) {
        p.model.push_word(word);
    }
    EXPECT_EQ(p.lines, 2u);  // the first word is latched at once: the port requests
    for (const std::uint16_t word : sent) {
        ASSERT_NE(read(pit::reg::kPsr) & pit::kPsrH1s, 0) << std::hex << word;
        const auto high = read(pit::reg::kPadr);
        const auto low = read(pit::reg::kPbdr);
        EXPECT_EQ(high << 8 | low, word);
    }
    EXPECT_EQ(read(pit::reg::kPsr) & pit::kPsrH1s, 0);
    EXPECT_EQ(p.lines, 0u);
    EXPECT_EQ(p.model.words_taken(), 3u);
    EXPECT_EQ(p.model.clocks_to_word_strobe(), Mc68230Model::kNever);

    p.set(pit::reg::kPgcr, pit::kPgcrMode16Bit);  // handshake off: words wait
    p.model.push_word(0x4242);
    EXPECT_EQ(read(pit::reg::kPsr) & pit::kPsrH1s, 0);
    p.set(pit::reg::kPgcr, pit::kPgcrMode16Bit | pit::kPgcrH12Enable);  // and on: latched
    EXPECT_NE(read(pit::reg::kPsr) & pit::kPsrH1s, 0);
    EXPECT_EQ(p.lines, 2u);
}

// A model that defers time (as the cage does at instants that are not its own) reads,
// interrupts and predicts exactly as one advanced eagerly, through the same script; and
// the kept next event is always the fresh prediction, whatever happened: time short of
// the event, the event itself, words pushed, the latch emptied, the timer stopped,
// restarted and reloaded.
TEST(Mc68230Timing, DeferredTimeIsSeenExactlyAsAdvancedTime) {
    Pit eager;
    Pit lazy;
    const auto both = [&](const auto& action) {
        action(eager);
        action(lazy);
    };
    const auto read = [](Pit& p, unsigned reg) {
        return p.bus.read8(kBase + pit::kLane.offset_of(reg));
    };
    both([](Pit& p) {
        p.set(pit::reg::kPgcr, pit::kPgcrMode16Bit | pit::kPgcrH12Enable);
        p.set(pit::reg::kPsrr, pit::kPsrrPirqPiack);
        p.set(pit::reg::kPacr, pit::kPcrH2Interlocked | pit::kPcrH1ServiceRequest);
        p.model.set_word_interval(70);
        p.start(3, 0);
    });
    std::uint64_t seed = 987654321;
    for (int step = 0; step < 20000; ++step) {
        seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
        const unsigned action = static_cast<unsigned>(seed >> 59);  // 0..31
        const std::uint64_t next = eager.model.clocks_to_next_event();
        ASSERT_EQ(next, std::min(eager.model.clocks_to_zero_detect(),
                                 eager.model.clocks_to_word_strobe()))
            << "step " << step;
        ASSERT_EQ(lazy.model.clocks_to_next_event(), next) << "step " << step;
        ASSERT_EQ(lazy.model.clocks_to_zero_detect(), eager.model.clocks_to_zero_detect());
        ASSERT_EQ(lazy.model.clocks_to_word_strobe(), eager.model.clocks_to_word_strobe());
        ASSERT_EQ(lazy.model.timer_irq_asserted(), eager.model.timer_irq_asserted());
        ASSERT_EQ(lazy.model.port_irq_asserted(), eager.model.port_irq_asserted());
        ASSERT_EQ(eager.lines, eager.asserted()) << "step " << step;
        ASSERT_EQ(lazy.lines, lazy.asserted()) << "step " << step;
        ASSERT_EQ(lazy.model.zero_detects(), eager.model.zero_detects());
        ASSERT_EQ(lazy.model.words_waiting(), eager.model.words_waiting());
        if (action < 20 && next != Mc68230Model::kNever) {
            // Short of the event in pieces, or onto it.
            const std::uint64_t clocks = 1 + (seed >> 20) % next;
            eager.model.advance(clocks);
            lazy.model.defer(clocks);
        } else if (action < 23) {
            both([&](Pit& p) { p.model.push_word(static_cast<std::uint16_t>(step)); });
        } else if (action < 28) {
            // Every register a driver could look at, the counter and the latch included.
            for (const unsigned reg :
                 {pit::reg::kPsr, pit::reg::kPadr, pit::reg::kPbdr, pit::reg::kCntrh,
                  pit::reg::kCntrm, pit::reg::kCntrl, pit::reg::kTsr}) {
                ASSERT_EQ(read(lazy, reg), read(eager, reg)) << "step " << step << " reg " << reg;
            }
        } else if (action < 29) {
            both([](Pit& p) { p.set(pit::reg::kTsr, pit::kTsrZeroDetect); });
        } else if (action < 30) {
            both([](Pit& p) { p.set(pit::reg::kTcr, 0); });
        } else if (action < 31) {
            const auto cpr = static_cast<std::uint32_t>(1 + (seed >> 40) % 9);
            both([&](Pit& p) { p.start(cpr, 0); });
        } else {
            const auto cpr = static_cast<std::uint32_t>((seed >> 40) % 3);
            both([&](Pit& p) { p.start(cpr, pit::kTcrRollOver); });
        }
    }
    EXPECT_EQ(lazy.model.counter(), eager.model.counter());
    EXPECT_GT(eager.model.zero_detects(), 100u);
    EXPECT_GT(eager.model.words_taken(), 100u);
}

}  // namespace
}  // namespace mitpar::devices

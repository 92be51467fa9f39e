// The two clocks an MVME340 timer gives a board: the tick's own (its expiries) and a
// free-running counter's (the learner's), against the MC68230 model.
#include <gtest/gtest.h>

#include <cstdint>

#include "board/cage/cage_table.hpp"
#include "board/mvme340/counter_clock.hpp"
#include "board/mvme340/tick_clock.hpp"
#include "board/mvme340/timer_tick.hpp"
#include "host_sim/devices/mc68230_model.hpp"
#include "host_sim/devices/model_bus.hpp"

namespace mitpar::board::mvme340 {
namespace {

constexpr std::uint32_t kBase = cage::pit_base(0);
constexpr std::uint64_t kClkPerUs = kPitClockHz / 1'000'000;

// Counts how often a clock read masked interrupts, and checks it restored them.
class CountingInterrupts final : public hal::InterruptControl {
  public:
    std::uint32_t disable() override {
        ++disables;
        masked = true;
        return 0;
    }
    void restore(std::uint32_t) override { masked = false; }

    int disables = 0;
    bool masked = false;
};

void nothing(void*) {}

class ClockTest : public ::testing::Test {
  protected:
    ClockTest() { bus_.map(kBase, kWindowSize, pit_); }

    devices::ModelBus bus_;
    devices::Mc68230Model pit_;
};

TEST_F(ClockTest, TickClockIsTheTimeTheExpiriesCoveredReadMasked) {
    Mc68230Tick tick(bus_, {kBase, kPitClockHz, kTickVector, true});
    CountingInterrupts interrupts;
    TickClock clock(tick, interrupts);
    EXPECT_EQ(clock.now(), 0u);  // before the tick starts
    ASSERT_EQ(tick.start(1000, &nothing, nullptr), hal::Status::kOk);
    for (int i = 0; i < 25; ++i) {
        pit_.advance(1000 * kClkPerUs);
        if (pit_.timer_irq_asserted()) {
            tick.handle_interrupt();
        }
    }
    EXPECT_EQ(clock.now(), 25'000u);
    EXPECT_EQ(interrupts.disables, 2);
    EXPECT_FALSE(interrupts.masked);
    tick.stop();
    pit_.advance(5000 * kClkPerUs);
    EXPECT_EQ(clock.now(), 25'000u);  // stands still while stopped
}

TEST_F(ClockTest, CounterClockRunsTheTimerFreeWithItsInterruptOff) {
    Mc68230CounterClock clock(bus_, kBase);
    ASSERT_EQ(clock.start(), hal::Status::kOk);
    EXPECT_EQ(pit_.preload(), kCounterMax);
    pit_.advance(std::uint64_t{kCounterMax} * kPrescaler * 3);  // through zero three times
    EXPECT_FALSE(pit_.timer_irq_asserted());
}

TEST_F(ClockTest, CounterClockCountsMicrosecondsAcrossCounterWraps) {
    Mc68230CounterClock clock(bus_, kBase);
    ASSERT_EQ(clock.start(), hal::Status::kOk);
    EXPECT_EQ(clock.now(), 0u);
    // 200 s in steps of 10 s, each under one wrap of the counter (67 s).
    const std::uint64_t step_us = 10'000'000;
    for (std::uint64_t t = step_us; t <= 200'000'000; t += step_us) {
        pit_.advance(step_us * kClkPerUs);
        // The first prescaled clock only loads the preload: one count behind.
        EXPECT_NEAR(static_cast<double>(clock.now()), static_cast<double>(t),
                    static_cast<double>(kPrescaler / kClkPerUs))
            << "at " << t << " us";
    }
}

TEST_F(ClockTest, CounterClockTakesNoTornReadWhileTheCounterCounts) {
    Mc68230CounterClock clock(bus_, kBase);
    ASSERT_EQ(clock.start(), hal::Status::kOk);
    // Every bus access takes one prescaled clock, so a borrow between the three byte
    // reads of the counter happens again and again.
    bus_.set_ticks_per_access(kPrescaler);
    hal::Microseconds previous = clock.now();
    for (int i = 0; i < 5000; ++i) {
        const hal::Microseconds now = clock.now();
        ASSERT_GE(now, previous) << "read " << i;
        // Each read is a few accesses: a torn one would jump by 256 counts (1 ms).
        ASSERT_LT(now - previous, 100u) << "read " << i;
        previous = now;
    }
    EXPECT_GT(previous, 5000u * 4);  // it did count: over a full byte's worth many times
}

TEST_F(ClockTest, CounterClockRefusesAClockOfNoWholeMegahertz) {
    Mc68230CounterClock clock(bus_, kBase, 7'372'800);
    EXPECT_EQ(clock.start(), hal::Status::kInvalidArgument);
    EXPECT_EQ(clock.now(), 0u);
}

}  // namespace
}  // namespace mitpar::board::mvme340

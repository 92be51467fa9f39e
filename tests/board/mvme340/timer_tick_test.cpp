#include "board/mvme340/timer_tick.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "board/cage/cage_table.hpp"
#include "host_sim/devices/mc68230_model.hpp"
#include "host_sim/devices/model_bus.hpp"
#include "host_sim/devices/recording_bus.hpp"

namespace mitpar::board::mvme340 {
namespace {

using devices::AccessSize;
using devices::write_access;
using hal::Status;

constexpr std::uint32_t kBase = cage::kServoTickConfig.base;
// CLK cycles per millisecond, and per prescaled timer clock.
constexpr std::uint64_t kClkPerMs = kPitClockHz / 1000;

std::uint32_t at(unsigned reg) {
    return kBase + kLane.offset_of(reg);
}

void count_tick(void* context) {
    ++*static_cast<int*>(context);
}

class TimerTickTest : public ::testing::Test {
  protected:
    TimerTickTest() { bus_.map(kBase, kWindowSize, pit_); }

    // Runs the model for cycles CLK cycles in steps, taking the interrupt like the CPU
    // would between steps.
    template <typename Tick>
    void run(Tick& tick, std::uint64_t cycles, std::uint64_t step = 100) {
        for (std::uint64_t done = 0; done < cycles; done += step) {
            pit_.advance(step);
            if (pit_.timer_irq_asserted()) {
                tick.handle_interrupt();
            }
        }
    }

    devices::ModelBus bus_;
    devices::Mc68230Model pit_;
};

TEST_F(TimerTickTest, StartHaltsLoadsVectorAndPreloadClearsStatusThenEnables) {
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    Mc68230Tick tick(recorder, cage::kServoTickConfig);
    int calls = 0;
    ASSERT_EQ(tick.start(1000, count_tick, &calls), Status::kOk);

    // 1 ms at 8 MHz / 32 is 250 prescaled clocks: CPR = 249 (one period is CPR + 1).
    const std::uint32_t cpr = 249;
    static_assert(kPitClockHz == 8'000'000, "the expected CPR below assumes the tabled clock");
    const std::vector<devices::Access> expected = {
        write_access(AccessSize::kByte, at(reg::kTcr), 0),
        write_access(AccessSize::kByte, at(reg::kTivr), kTickVector),
        write_access(AccessSize::kByte, at(reg::kCprh), (cpr >> 16) & 0xFF),
        write_access(AccessSize::kByte, at(reg::kCprm), (cpr >> 8) & 0xFF),
        write_access(AccessSize::kByte, at(reg::kCprl), cpr & 0xFF),
        write_access(AccessSize::kByte, at(reg::kTsr), kTsrZeroDetect),
        write_access(AccessSize::kByte, at(reg::kTcr),
                     kTcrToutVectored | kTcrClockPrescaled | kTcrEnable),
    };
    EXPECT_EQ(recorder.log(), expected);
    EXPECT_EQ(pit_.preload(), cpr);
    EXPECT_TRUE(pit_.timer_vectored());
    EXPECT_EQ(pit_.timer_vector(), kTickVector);
    EXPECT_EQ(tick.period(), 1000u);
}

TEST_F(TimerTickTest, FirstExpiryComesExactlyOnePeriodAfterStart) {
    Mc68230Tick tick(bus_, cage::kServoTickConfig);
    int calls = 0;
    ASSERT_EQ(tick.start(1000, count_tick, &calls), Status::kOk);
    pit_.advance(kClkPerMs - 1);
    EXPECT_FALSE(pit_.timer_irq_asserted());
    pit_.advance(1);
    EXPECT_TRUE(pit_.timer_irq_asserted());
}

TEST_F(TimerTickTest, AcknowledgeClearsTsrAndDropsTheRequest) {
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    Mc68230Tick tick(recorder, cage::kServoTickConfig);
    int calls = 0;
    ASSERT_EQ(tick.start(1000, count_tick, &calls), Status::kOk);
    pit_.advance(kClkPerMs);
    ASSERT_TRUE(pit_.timer_irq_asserted());
    recorder.clear();
    tick.handle_interrupt();
    const std::vector<devices::Access> expected = {
        write_access(AccessSize::kByte, at(reg::kTsr), kTsrZeroDetect),
    };
    EXPECT_EQ(recorder.log(), expected);
    EXPECT_FALSE(pit_.timer_irq_asserted());
    EXPECT_EQ(calls, 1);
}

TEST_F(TimerTickTest, HandlerRunsOncePerExpiryInModelTime) {
    Mc68230Tick tick(bus_, cage::kServoTickConfig);
    int calls = 0;
    ASSERT_EQ(tick.start(1000, count_tick, &calls), Status::kOk);
    run(tick, 10 * kClkPerMs);
    EXPECT_EQ(calls, 10);
    EXPECT_EQ(pit_.zero_detects(), 10u);
    EXPECT_EQ(tick.expiries(), 10u);

    tick.stop();
    run(tick, 5 * kClkPerMs);
    EXPECT_EQ(calls, 10);
    EXPECT_FALSE(pit_.timer_irq_asserted());
}

TEST_F(TimerTickTest, PeriodIsTheOneTheCounterCanRealise) {
    Mc68230Tick tick(bus_, cage::kServoTickConfig);
    int calls = 0;
    // 333 us is 83.25 prescaled clocks: the timer runs 83 of them, 332 us.
    ASSERT_EQ(tick.start(333, count_tick, &calls), Status::kOk);
    EXPECT_EQ(tick.period(), 332u);
    EXPECT_EQ(pit_.preload(), 82u);
    run(tick, 83 * kPrescaler * 3, 1);
    EXPECT_EQ(calls, 3);
}

TEST_F(TimerTickTest, RefusesPeriodsTheCounterCannotHoldOrAMissingHandler) {
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    Mc68230Tick tick(recorder, cage::kServoTickConfig);
    int calls = 0;
    const hal::Microseconds clock_us = kPrescaler * 1'000'000 / kPitClockHz;  // 4 us
    EXPECT_EQ(tick.start(clock_us, count_tick, &calls), Status::kInvalidArgument);
    EXPECT_EQ(tick.start((kCounterMax + 2ULL) * clock_us, count_tick, &calls),
              Status::kInvalidArgument);
    EXPECT_EQ(tick.start(~hal::Microseconds{0}, count_tick, &calls), Status::kInvalidArgument);
    EXPECT_EQ(tick.start(1000, nullptr, nullptr), Status::kInvalidArgument);
    EXPECT_TRUE(recorder.log().empty());
    EXPECT_EQ(tick.start((kCounterMax + 1ULL) * clock_us, count_tick, &calls), Status::kOk);
    EXPECT_EQ(pit_.preload(), kCounterMax);
}

TEST_F(TimerTickTest, AbsentBoardIsABusError) {
    devices::ModelBus empty;
    Mc68230Tick tick(empty, cage::kServoTickConfig);
    int calls = 0;
    EXPECT_EQ(tick.start(1000, count_tick, &calls), Status::kBusError);
}

}  // namespace
}  // namespace mitpar::board::mvme340

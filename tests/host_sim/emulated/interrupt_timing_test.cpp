// The interrupt measurements on a scripted sequence of requests, entries and returns.
#include "host_sim/emulated/interrupt_timing.hpp"

#include <gtest/gtest.h>

namespace mitpar::emulated {
namespace {

TEST(InterruptTiming, AHandlerIsTimedFromEntryToItsReturnAndANestedOneInsideIt) {
    InterruptTiming timing;
    timing.request_raised(5, 100);
    timing.entered(0x40, 5, {130, 200}, 10);  // the mailbox, 30 clocks after its request
    timing.request_raised(6, 150);
    timing.entered(0x48, 6, {170, 260}, 20);  // the tick, inside it
    timing.returned({470, 710}, 80);          // the tick: 300 clocks (450 worst), 60 instructions
    timing.returned({600, 900}, 100);         // the mailbox: 470 clocks (700 worst)
    const InterruptTiming::Handler& tick = timing.handler(0x48);
    EXPECT_EQ(tick.runs, 1u);
    EXPECT_EQ(timing.entries(0x48), 1u);
    EXPECT_EQ(tick.cycles, 300u);
    EXPECT_EQ(tick.worst_case_cycles, 450u);
    EXPECT_EQ(tick.max_instructions, 60u);
    const InterruptTiming::Handler& mailbox = timing.handler(0x40);
    EXPECT_EQ(mailbox.max_cycles, 470u);
    EXPECT_EQ(mailbox.max_worst_case_cycles, 700u);
    EXPECT_EQ(mailbox.instructions, 90u);
    EXPECT_EQ(timing.max_depth(), 2u);
    EXPECT_EQ(timing.max_latency_cycles(), 30u);
}

TEST(InterruptTiming, MeanAndMaxOverRunsAndTheWorstLatencyIsKept) {
    InterruptTiming timing;
    const std::uint64_t waits[] = {10, 250, 40};
    std::uint64_t now = 0;
    for (const std::uint64_t wait : waits) {
        timing.request_raised(6, now);
        now += wait;
        timing.entered(0x48, 6, {now, 2 * now}, now);
        now += wait * 2;
        timing.returned({now, 2 * now}, now);
        timing.request_lowered(6);
        now += 1000;
    }
    const InterruptTiming::Handler& tick = timing.handler(0x48);
    EXPECT_EQ(tick.runs, 3u);
    EXPECT_EQ(tick.cycles, 600u);
    EXPECT_EQ(tick.max_cycles, 500u);
    EXPECT_EQ(tick.max_worst_case_cycles, 1000u);
    EXPECT_EQ(timing.max_latency_cycles(), 250u);
    EXPECT_EQ(timing.max_depth(), 1u);
}

TEST(InterruptTiming, TooDeepAndUnmatchedAreCountedNotMistimed) {
    InterruptTiming timing;
    for (unsigned i = 0; i < InterruptTiming::kMaxNesting + 2; ++i) {
        timing.entered(0x20 + i, 0, {i, i}, i);  // exceptions: no request to wait for
    }
    EXPECT_EQ(timing.overflows(), 2u);
    EXPECT_EQ(timing.entries(0x20), 1u);  // entered, not yet returned
    EXPECT_EQ(timing.handler(0x20).runs, 0u);
    EXPECT_EQ(timing.max_depth(), InterruptTiming::kMaxNesting + 2);
    for (unsigned i = 0; i < InterruptTiming::kMaxNesting + 3; ++i) {
        timing.returned({100, 100}, 100);
    }
    EXPECT_EQ(timing.unmatched_returns(), 1u);
    // The outermost handler is the first entered: vector 0x20, timed 100 clocks.
    EXPECT_EQ(timing.handler(0x20).max_cycles, 100u);
    EXPECT_EQ(timing.handler(0x20 + InterruptTiming::kMaxNesting).runs, 0u);
    EXPECT_EQ(timing.max_latency_cycles(), 0u);
}

}  // namespace
}  // namespace mitpar::emulated

// The learner's branch-point decision on the emulated learner board (the decision probe
// of the m68k build, firmware/probes/decision_probe.cpp): at 300 states, about what the
// thesis' table held, the lookup and best move take at most 100 us of the 16 MHz 68020 in
// the cycle model (the thesis' list search took about 3 ms); the figures at 300 states
// and at the table's capacity are printed.
#include "host_sim/emulated/decision_timing.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "firmware/learner/learner_image.hpp"
#include "host_sim/emulated/emulated_cage.hpp"

namespace mitpar::emulated {
namespace {

constexpr std::uint64_t kDecisionBudgetMicroseconds = 100;
constexpr std::uint64_t kDecisionBudgetClocks =
    kDecisionBudgetMicroseconds * EmulatedCage::kCpuClockHz / 1'000'000;
constexpr std::uint32_t kThesisStates = 300;

std::filesystem::path probe_path(const char* extension) {
    return std::filesystem::path(MITPAR_M68K_BUILD_DIR) / "firmware" / "probes" /
           (std::string("decision_probe") + extension);
}

void print(const char* what, const ClockFigures& f) {
    std::printf(
        "  %-34s %5u runs  clocks mean %7.1f max %6llu (%5.1f us)  instructions mean %6.1f max "
        "%5llu\n",
        what, f.runs, f.mean_clocks(), static_cast<unsigned long long>(f.max_clocks),
        static_cast<double>(f.max_clocks) * 1e6 / EmulatedCage::kCpuClockHz, f.mean_instructions(),
        static_cast<unsigned long long>(f.max_instructions));
}

TEST(DecisionTiming, TheLearnersDecisionAt300StatesTakesAtMost100MicrosecondsAt16MHz) {
    for (const char* extension : {".srec", ".elf"}) {
        ASSERT_TRUE(std::filesystem::exists(probe_path(extension)))
            << probe_path(extension) << " is missing: cross-build first (./mitpar firmware)";
    }
    const DecisionTiming timing =
        time_decisions(probe_path(".srec").string(), probe_path(".elf").string());

    std::printf("decision probe: the marks alone %llu clocks, %llu instructions (taken off)\n",
                static_cast<unsigned long long>(timing.marks_clocks),
                static_cast<unsigned long long>(timing.marks_instructions));
    for (const TableDecisions& table : timing.tables) {
        std::printf("table of %u states:\n", table.table_size);
        print("decision (lookup + best move)", table.decision());
        print("  at a state in the table", table.known_state);
        print("  at a new state", table.new_state);
        print("branch point (MoveDriver::step)", table.branch_point);
    }

    // The marks cost the same every time: what is taken off is what they took.
    EXPECT_GT(timing.marks.runs, 0u);
    EXPECT_EQ(timing.marks.max_clocks, timing.marks_clocks);

    const TableDecisions* thesis = timing.at(kThesisStates);
    ASSERT_NE(thesis, nullptr) << timing.console;
    EXPECT_EQ(thesis->known_state.runs, kThesisStates);  // every state in the table, once
    EXPECT_GT(thesis->new_state.runs, 0u);
    EXPECT_GT(thesis->decision().mean_clocks(), 0.0);
    EXPECT_LE(thesis->decision().max_clocks, kDecisionBudgetClocks);

    const TableDecisions* full = timing.at(firmware::learner::kLearnedStates);
    ASSERT_NE(full, nullptr) << timing.console;
    EXPECT_EQ(full->known_state.runs, firmware::learner::kLearnedStates);
    EXPECT_GT(full->new_state.runs, 0u);
    EXPECT_GT(full->branch_point.runs, 0u);
}

}  // namespace
}  // namespace mitpar::emulated

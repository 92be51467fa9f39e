// What the learner's branch-point decision costs on the IV-3201A's 16 MHz 68020 + 68881,
// as the cycle model times it: the decision probe image (firmware/probes/decision_probe.cpp)
// runs on the learner board of an emulated cage, and each piece of work between its marks
// (firmware/probes/decision_probe_marks.hpp) is timed by watching the two marks' first
// instructions: the clocks and instructions run at the end mark less those at the begin
// mark, less what the marks cost by themselves (their calls and returns, timed alone).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "host_sim/emulated/clock_figures.hpp"

namespace mitpar::emulated {

// One table size's runs.
struct TableDecisions {
    std::uint32_t table_size = 0;
    ClockFigures known_state;   // learner::best_move at a state in the table
    ClockFigures new_state;     // at a state not in it
    ClockFigures branch_point;  // learner::MoveDriver::step that opens a branch point
    // The decision, lookup and best move, whichever the state: both of the above.
    ClockFigures decision() const;
};

struct DecisionTiming {
    std::vector<TableDecisions> tables;  // in the order the probe ran them
    ClockFigures marks;                  // the marks alone, as measured
    std::uint64_t marks_clocks = 0;      // taken off every run: the least the marks took
    std::uint64_t marks_instructions = 0;
    std::string console;  // what the probe printed

    // Null if the probe ran no table of that size.
    const TableDecisions* at(std::uint32_t table_size) const;
};

// Runs the probe's S-records (its marks found in its ELF file's symbols) to its return to
// the monitor. Throws std::runtime_error naming the image when a mark is missing, the probe
// faults, stops or ends without "status 0", has not finished after kDecisionProbeTimeLimit
// of simulated time, or its marks do not pair (srec::SrecError, elf::ElfError for files
// that cannot be read).
DecisionTiming time_decisions(const std::string& srec_path, const std::string& elf_path);

inline constexpr std::uint64_t kDecisionProbeTimeLimitSeconds = 60;

}  // namespace mitpar::emulated

// What the decision probe image (decision_probe.cpp) and the host that times it
// (host_sim/emulated/decision_timing.hpp) agree on: two functions the image calls around
// each piece of work, which the host finds by name in the image's symbol table and
// watches at their first instruction, and what the begin mark's arguments say.
//
// m68k-elf's calling convention stacks the arguments above the return address: at the
// first instruction of decision_probe_begin, `work` is the long word at 4(SP) and
// `table_size` the one at 8(SP).
#pragma once

#include <cstdint>

namespace mitpar::firmware::probes {

inline constexpr char kDecisionBeginMark[] = "decision_probe_begin";
inline constexpr char kDecisionEndMark[] = "decision_probe_end";

// What runs between a begin mark and the next end mark.
enum class TimedWork : std::uint32_t {
    kMarksOnly = 0,    // nothing: what the two marks cost by themselves
    kKnownState = 1,   // learner::best_move at a state in the table
    kNewState = 2,     // learner::best_move at a state not in it
    kBranchPoint = 3,  // learner::MoveDriver::step on the measurement that opens a branch point
};

}  // namespace mitpar::firmware::probes

extern "C" {
void decision_probe_begin(std::uint32_t work, std::uint32_t table_size);
void decision_probe_end();
}

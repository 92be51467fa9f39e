// What the images cost on the target, from an emulated cage after a run: timing.json of
// `mitpar-sim run --engine emulated`. Per image: instructions and clocks, and per
// interrupt entry its runs, instructions and clocks (mean and max, at the cache case the
// cage's time runs on and at the manual's worst case), the share of its period for the
// periodic ones, the stack's high-water mark against its size, the worst latency from a
// request to its handler and how deep handlers nested. Clocks are the 68020's at
// EmulatedCage::kCpuClockHz.
#pragma once

#include <optional>
#include <string>

#include <utility>
#include <vector>

#include "host_sim/emulated/clock_figures.hpp"
#include "host_sim/emulated/emulated_cage.hpp"

namespace mitpar::emulated {

// The interrupt sources of the cage's images, and the period of the periodic ones (0
// for the mailbox, which comes when a peer rings).
struct InterruptSource {
    hal::BoardId board;
    unsigned vector;
    const char* name;
    unsigned period_us;
};

// The ticks' periods are the images' own (their configurations say them, not the cage).
struct TickPeriods {
    unsigned servo_us = 0;
    unsigned force_io_us = 0;
};

// The servo's and force/IO's ticks, force/IO's JR3 port (a word at a time, as the
// interface sends them) and every board's mailbox; none for a vector no source has.
std::optional<InterruptSource> interrupt_source(hal::BoardId board, unsigned vector,
                                                const TickPeriods& periods);

// The learner's branch-point decision (learner::best_move: the lookup and the best move):
// its calls in this run at the table it grew to, and from the decision probe at fixed
// table sizes (decision_timing.hpp). A part that could not be measured says why.
struct DecisionReport {
    std::optional<ClockFigures> in_run;
    std::size_t table_states = 0;  // the learner's table at the end of the run
    std::vector<std::pair<std::uint32_t, ClockFigures>> at_table_size;  // from the probe
    std::vector<std::string> notes;
};

// The report as JSON text (ends in a newline).
std::string timing_report_json(EmulatedCage& cage, const TickPeriods& periods,
                               const DecisionReport& decision);

// The servo tick's longest run as a share of its period (cache case; worst case).
struct TickShare {
    double cache = 0.0;
    double worst = 0.0;
};
TickShare servo_tick_worst_share(const EmulatedCage& cage, unsigned servo_period_us);

}  // namespace mitpar::emulated

#pragma once
// The seam between `mitpar-sim run` and the simulated cell. The cell (three firmware
// images on the lockstep engine) implements SeriesRunner; the CLI hands it a plan and an
// observer that logs, times and reports what the learner sends to the host.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "firmware/protocol/messages.hpp"
#include "host_sim/series/series_plan.hpp"
#include "learner/state_table.hpp"

namespace mitpar::series {

// Called on the runner's thread, in the order the host receives the messages.
class SeriesObserver {
  public:
    virtual ~SeriesObserver() = default;
    // Every AssemblyRecord, kStarted announcements included; sim_time_us is the simulated
    // time (since the series began) at which the host received it.
    virtual void on_assembly(const protocol::AssemblyRecord& record, std::uint64_t sim_time_us) = 0;
    // The branch points of an assembly, after its finishing AssemblyRecord, in order.
    virtual void on_branch_point(const protocol::BranchPointRecord& record) = 0;
    // What a board printed on its console, in order, handed on while the series runs so
    // that the runner need not keep it; SeriesOutcome::consoles has the rest.
    virtual void on_console(const std::string& /*board*/, std::string_view /*text*/) {}
    // One line of what the operator did at the cage beyond the routine resets (a wedged
    // peg freed by hand), as it happens.
    virtual void on_operator(const std::string& /*line*/) {}
};

struct SeriesOutcome {
    bool completed = false;         // every planned assembly finished
    std::string error;              // why not, when !completed (e.g. a stalled board)
    std::uint64_t sim_time_us = 0;  // simulated time the whole series took
    // The learned table at the end, in insertion order (StateTable::entry(0..size-1)),
    // distances in ring-slot order as the learner stores them.
    std::vector<learner::StateEntry> table;
    // What each board printed on its console after what SeriesObserver::on_console
    // received, in board order.
    struct Console {
        std::string board;  // "servo", "force_io", "learner"
        std::string text;
    };
    std::vector<Console> consoles;
    // Pegs the operator freed by hand (the series went on each time).
    std::uint32_t pegs_freed = 0;
    // What the images cost on the target, as timing.json holds it; empty from an engine
    // that does not model the target's time.
    std::string timing_json;
};

class SeriesRunner {
  public:
    virtual ~SeriesRunner() = default;
    virtual SeriesOutcome run(const SeriesPlan& plan, SeriesObserver& observer) = 0;
};

}  // namespace mitpar::series

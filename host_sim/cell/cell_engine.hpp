// What runs the cell's three boards: the engine under a Cell (cell.hpp). The native
// engine (native_engine.hpp) runs the host-compiled images on the lockstep scheduler; the
// emulated engine (emulated_engine.hpp) runs the cross-built 68020 images on three
// emulated CPUs. Both drive the same cage of device models and the same plant, so the
// host's side of the cell — consoles, the assembly log on the memory board, part changes,
// the operator — is one piece of code above either.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "hal/board_id.hpp"
#include "hal/shared_window.hpp"
#include "host_sim/engine/cage_model.hpp"
#include "host_sim/engine/faults.hpp"
#include "host_sim/engine/scheduler.hpp"
#include "host_sim/engine/sim_time.hpp"
#include "host_sim/plant/plant_config.hpp"

namespace mitpar::cell {

class CellEngine {
  public:
    virtual ~CellEngine() = default;

    // "native" or "emulated", as `mitpar-sim run --engine` names them.
    virtual const char* name() const = 0;
    virtual engine::CageModel& cage() = 0;
    // Scheduled faults, applied before anything else at their time.
    virtual engine::FaultInjector& faults() = 0;
    // The memory board as the host reads it over VMEbus (the assembly log's ring).
    virtual hal::SharedWindow host_view_of_memory_board() = 0;
    // Whether the board's image has booted far enough to take part. Read between steps.
    virtual bool ready(hal::BoardId board) const = 0;

    // Runs up to `limit` (absolute simulated time), asking `condition` after every step
    // (a scheduler instant; an emulated quantum) and stopping when it holds, or when a
    // board stops (stalled image, interrupt storm, halted CPU).
    virtual engine::RunResult run_until(engine::SimTime limit,
                                        engine::Scheduler::StopCondition condition,
                                        void* context) = 0;

    // What the images cost on the target so far, as timing.json holds it, with the size
    // the learner's table has grown to; empty from an engine that does not model the
    // target's time.
    virtual std::string timing_json(std::size_t /*table_states*/) { return {}; }

    // Everything the board printed on its console since the cage started.
    const std::string& console(hal::BoardId board) { return cage().console(board).transmitted(); }
};

// Builds a cell's engine for a plant and seed; throws (std::invalid_argument,
// std::runtime_error) naming what it could not set up.
using EngineFactory =
    std::function<std::unique_ptr<CellEngine>(const plant::PlantConfig&, std::uint64_t seed)>;

}  // namespace mitpar::cell

// The emulated engine: the cross-built images (DIR/servo.srec, DIR/force_io.srec,
// DIR/learner.srec) on the emulated cage's three 68020s (host_sim/emulated/
// emulated_cage.hpp), each loaded and started as the monitor's LO and G would.
//
// The learner's branch-point decision (learner::best_move) is timed over the run when
// learner.elf lies beside learner.srec, and at fixed table sizes by the decision probe
// (DIR/probes/decision_probe.srec, firmware/probes/) when timing.json is asked for.
//
// A step is one emulated quantum; faults due within a quantum apply at its start. A board
// is ready once its CPU runs and its DPRAM block is formatted (the magic word the image
// writes last in format_block: its peers can attach from then on). A CPU that halts
// (double bus fault, a vector its image left to the monitor, an exit to the monitor)
// stops the run, naming the board and what the CPU did.
#pragma once

#include <filesystem>
#include <memory>

#include "host_sim/cell/cell_engine.hpp"
#include "host_sim/emulated/call_timing.hpp"
#include "host_sim/emulated/emulated_cage.hpp"
#include "host_sim/engine/trace.hpp"

namespace mitpar::cell {

class EmulatedEngine final : public CellEngine {
  public:
    // Throws srec::SrecError or std::runtime_error naming the image file and what was
    // wrong with it.
    EmulatedEngine(const plant::PlantConfig& plant, std::uint64_t seed,
                   const std::filesystem::path& images);

    const char* name() const override { return "emulated"; }
    engine::CageModel& cage() override { return cage_.cage(); }
    engine::FaultInjector& faults() override { return faults_; }
    hal::SharedWindow host_view_of_memory_board() override;
    bool ready(hal::BoardId board) const override;
    engine::RunResult run_until(engine::SimTime limit, engine::Scheduler::StopCondition condition,
                                void* context) override;
    std::string timing_json(std::size_t table_states) override;

    emulated::EmulatedCage& emulated() { return cage_; }

  private:
    // A CPU that stopped running, as the run's result; kTimeLimit when all run.
    engine::RunResult halted();

    emulated::EmulatedCage cage_;
    std::filesystem::path images_;
    std::unique_ptr<emulated::CallTiming> decisions_;  // null: no learner.elf to find it in
    std::string decisions_note_;
    engine::FaultInjector faults_;
    engine::Trace trace_;
    bool stalled_[hal::kBoardCount] = {};
};

// The image file of a board in an image folder: DIR/servo.srec and so on.
std::filesystem::path image_file(const std::filesystem::path& images, hal::BoardId board);

// The emulated engine on the images in `images` (build/m68k/firmware after ./mitpar firmware).
EngineFactory emulated_engine(std::filesystem::path images);

}  // namespace mitpar::cell

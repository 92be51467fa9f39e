// The cage with its three processor boards emulated: three EmulatedCpus (servo,
// force/IO, learner) on one engine::CageModel, sharing the DPRAM windows and the memory
// board (CageMemory), each running its cross-built image as the monitor's LO and G would
// start it.
//
// Lockstep in simulated time, in quanta of kQuantum: each running CPU runs to the
// quantum's end in its own clocks (a CPU that passed it by a block starts the next
// quantum that much later), then the cage's models advance to the quantum's end and the
// plant steps at its period as the native scheduler steps it (engine/scheduler.cpp:
// amplifier commands in, encoders and one JR3 scan out). A device's interrupt raised
// within a quantum is seen at the next quantum's block starts, so interrupt latency is
// up to a quantum; CPUs see each other's DPRAM stores at once, in board order within a
// quantum. Deterministic: no wall clock, the same images and inputs give the same run.
//
// Consoles: each board's DUART model (the CPUs reach it through the cage's bus) records
// what the image writes and feeds it what a test types.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "hal/board_id.hpp"
#include "host_sim/emulated/cage_memory.hpp"
#include "host_sim/emulated/emulated_cpu.hpp"
#include "host_sim/engine/cage_model.hpp"
#include "host_sim/engine/sim_time.hpp"
#include "host_sim/plant/plant.hpp"

namespace mitpar::emulated {

class EmulatedCage {
  public:
    static constexpr std::uint64_t kCpuClockHz = 16'000'000;  // the IV-3201A's 68020
    static constexpr engine::SimTime kQuantum = 50 * engine::kMicrosecond;
    static constexpr std::uint64_t kClocksPerQuantum =
        kQuantum * kCpuClockHz / engine::kSecond;  // 800
    static_assert(kClocksPerQuantum * engine::kSecond == kQuantum * kCpuClockHz,
                  "a quantum is a whole number of CPU clocks");

    // Throws std::invalid_argument for a plant step that is not a whole number of quanta.
    EmulatedCage(const plant::PlantConfig& plant, std::uint64_t seed,
                 engine::SimTime plant_dt = engine::kMillisecond);

    // Loads the S-record file into the board's CPU and starts it at its entry, now; throws
    // (srec::SrecError, std::runtime_error) naming the file and what was wrong.
    void boot(hal::BoardId board, const std::string& srec_path);

    // Runs whole quanta until at least `duration` more simulated time has passed.
    void run_for(engine::SimTime duration);
    engine::SimTime now() const { return cage_.now(); }

    // A line typed at the board's console (a carriage return after it).
    void type(hal::BoardId board, const std::string& line);
    const std::string& console(hal::BoardId board) { return cage_.console(board).transmitted(); }

    EmulatedCpu& cpu(hal::BoardId board) { return *cpus_[hal::index_of(board)]; }
    engine::CageModel& cage() { return cage_; }
    CageMemory& memory() { return memory_; }

  private:
    void run_quantum();

    engine::CageModel cage_;
    CageMemory memory_;
    std::array<std::unique_ptr<EmulatedCpu>, hal::kBoardCount> cpus_;
    // Per CPU: cage clocks (simulated time in CPU clocks) minus the CPU's own clocks, fixed
    // when it boots, so a CPU started late runs from then on, not from time 0.
    std::array<std::uint64_t, hal::kBoardCount> clock_offset_{};
    engine::SimTime plant_dt_;
    engine::SimTime next_plant_;
};

}  // namespace mitpar::emulated

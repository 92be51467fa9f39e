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
// what the image writes and feeds it what a test types. A board started in its ROM
// monitor (start_in_monitor) has a RomMonitor at its console instead while it is in the
// monitor: the monitor takes the terminal's bytes, an LO download is written into the
// CPU's RAM and G starts the CPU there as boot() does; an image that ends in the monitor
// gets its prompt again.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "hal/board_id.hpp"
#include "host_sim/emulated/cage_memory.hpp"
#include "host_sim/emulated/emulated_cpu.hpp"
#include "host_sim/emulated/rom_monitor.hpp"
#include "host_sim/engine/cage_model.hpp"
#include "host_sim/engine/sim_time.hpp"
#include "host_sim/plant/plant.hpp"

namespace mitpar::emulated {

class EmulatedCage {
  public:
    static constexpr std::uint64_t kCpuClockHz = EmulatedCpu::kClockHz;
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
    // The board waits in its ROM monitor with nothing loaded (mitpar-load's default
    // dialogue; an image may load into the RAM above the monitor's and below the DPRAM
    // window). Its CPU starts on the monitor's G.
    void start_in_monitor(hal::BoardId board);
    bool in_monitor(hal::BoardId board) const;
    // Null for a board never started in its monitor.
    const RomMonitor* monitor(hal::BoardId board) const {
        return monitors_[hal::index_of(board)].get();
    }

    // Runs whole quanta until at least `duration` more simulated time has passed.
    void run_for(engine::SimTime duration);
    // One quantum: every running CPU, then the models and the plant.
    void run_quantum();
    // A stalled CPU runs no instructions and takes no interrupts (it hangs); its clock is
    // held with the cage's, so it resumes from the present, not with a quantum's backlog.
    void set_stalled(hal::BoardId board, bool stalled) { stalled_[hal::index_of(board)] = stalled; }
    bool stalled(hal::BoardId board) const { return stalled_[hal::index_of(board)]; }
    engine::SimTime now() const { return cage_.now(); }

    // A line typed at the board's console (a carriage return after it).
    void type(hal::BoardId board, const std::string& line);
    // Bytes from the board's terminal, in order: to its monitor while the board is in
    // it, to its DUART's receiver otherwise.
    void receive(hal::BoardId board, std::string_view bytes);
    // What the board's console sent since the last call, the monitor's replies and the
    // image's output in the order they came.
    std::string take_console_output(hal::BoardId board);
    // The image's output through the DUART, from the start.
    const std::string& console(hal::BoardId board) { return cage_.console(board).transmitted(); }

    EmulatedCpu& cpu(hal::BoardId board) { return *cpus_[hal::index_of(board)]; }
    const EmulatedCpu& cpu(hal::BoardId board) const { return *cpus_[hal::index_of(board)]; }
    engine::CageModel& cage() { return cage_; }
    CageMemory& memory() { return memory_; }
    const CageMemory& memory() const { return memory_; }

  private:
    void start_cpu(hal::BoardId board, std::uint32_t entry);
    // The DUART's output not yet in console_output_, then the monitor's.
    void collect_console(unsigned board);

    engine::CageModel cage_;
    CageMemory memory_;
    std::array<std::unique_ptr<EmulatedCpu>, hal::kBoardCount> cpus_;
    // Per CPU: cage clocks (simulated time in CPU clocks) minus the CPU's own clocks, fixed
    // when it boots, so a CPU started late runs from then on, not from time 0.
    std::array<std::uint64_t, hal::kBoardCount> clock_offset_{};
    std::array<bool, hal::kBoardCount> stalled_{};
    std::array<std::unique_ptr<RomMonitor>, hal::kBoardCount> monitors_;
    std::array<std::string, hal::kBoardCount> console_output_;
    std::array<std::size_t, hal::kBoardCount> duart_collected_{};  // sent by each DUART
    engine::SimTime plant_dt_;
    engine::SimTime next_plant_;
};

}  // namespace mitpar::emulated

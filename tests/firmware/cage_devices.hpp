// One processor board of the host simulation's cage (host_sim/engine) as the boot
// harness's devices, so a cross-built image runs with the models the host's drivers
// run on, at the board tables' addresses: every access in the board's mailbox, A16 and
// A24 windows goes to the cage's bus for that CPU; the board's interrupt routes
// (cage_table.hpp) are its requests, each with the vector its acknowledge would fetch
// from the model. The board's DPRAM window is the cage's too (layout() leaves it out of
// the harness's RAM), so a test can stand in for the other boards through it. The
// console stays the harness's.
//
// Time: each instruction is `ns_per_instruction` of cage time. With a plant_dt the
// plant is stepped at that period (encoders move with the DACs, the JR3 streams its
// words to the port); without one the encoders stand still and the JR3 is silent.
#pragma once

#include <cstdint>
#include <span>

#include "hal/board_id.hpp"
#include "host_sim/engine/cage_model.hpp"
#include "toolchain/boot_harness/boot_harness.hpp"

namespace mitpar::test {

class CageDevices final : public toolchain::HarnessDevices {
  public:
    CageDevices(engine::CageModel& cage, hal::BoardId board, std::uint64_t ns_per_instruction,
                engine::SimTime plant_dt = 0);

    static toolchain::BootHarnessLayout layout();
    static std::span<const toolchain::DeviceWindow> windows();

    std::uint32_t read(std::uint32_t address, unsigned size) override;
    void write(std::uint32_t address, unsigned size, std::uint32_t value) override;
    toolchain::InterruptRequest poll(std::uint64_t instructions) override;

    // Accesses no model answered (each a bus error on the real board).
    std::uint64_t bus_errors() { return cage_.bus(board_).bus_error_count(); }

  private:
    engine::CageModel& cage_;
    hal::BoardId board_;
    std::uint64_t ns_per_instruction_;
    engine::SimTime plant_dt_;
    engine::SimTime plant_time_ = 0;
};

}  // namespace mitpar::test

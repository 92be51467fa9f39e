#include "tests/firmware/cage_devices.hpp"

#include <stdexcept>

#include "board/common/vme.hpp"
#include "board/ironics_iv3201a/board_table.hpp"
#include "host_sim/engine/interrupt_acknowledge.hpp"
#include "host_sim/engine/jr3_words.hpp"

namespace mitpar::test {

namespace iv = board::iv3201a;

namespace {

constexpr std::uint32_t kPage = 0x1000;
constexpr toolchain::DeviceWindow kWindows[] = {
    {iv::kDpramWindowBase, iv::kDpramWindowSize},
    {iv::mailbox::kLocalBase, kPage},
    {iv::kVmeA24LocalBase, board::vme::kA24Size},
    {iv::kVmeA16LocalBase, board::vme::kA16Size},
};

}  // namespace

CageDevices::CageDevices(engine::CageModel& cage, hal::BoardId board,
                         std::uint64_t ns_per_instruction, engine::SimTime plant_dt)
    : cage_(cage), board_(board), ns_per_instruction_(ns_per_instruction), plant_dt_(plant_dt) {
    if (plant_dt_ != 0) {
        cage_.set_jr3_word_interval(plant_dt_ / engine::kJr3WordsPerSample);
    }
}

toolchain::BootHarnessLayout CageDevices::layout() {
    toolchain::BootHarnessLayout layout;
    layout.ram_base = iv::kRamBase;
    layout.ram_size = iv::kDpramWindowBase - iv::kRamBase;
    layout.duart_base = iv::kDuartBase;
    return layout;
}

std::span<const toolchain::DeviceWindow> CageDevices::windows() {
    return kWindows;
}

std::uint32_t CageDevices::read(std::uint32_t address, unsigned size) {
    engine::CpuBus& bus = cage_.bus(board_);
    switch (size) {
        case 1:
            return bus.read8(address);
        case 2:
            return bus.read16(address);
        case 4:
            return bus.read32(address);
        default:
            throw std::invalid_argument("cage devices: a " + std::to_string(size) + "-byte read");
    }
}

void CageDevices::write(std::uint32_t address, unsigned size, std::uint32_t value) {
    engine::CpuBus& bus = cage_.bus(board_);
    switch (size) {
        case 1:
            bus.write8(address, static_cast<std::uint8_t>(value));
            return;
        case 2:
            bus.write16(address, static_cast<std::uint16_t>(value));
            return;
        case 4:
            bus.write32(address, value);
            return;
        default:
            throw std::invalid_argument("cage devices: a " + std::to_string(size) + "-byte write");
    }
}

toolchain::InterruptRequest CageDevices::poll(std::uint64_t instructions) {
    const engine::SimTime now = instructions * ns_per_instruction_;
    if (now > cage_.now()) {
        cage_.advance_to(now);
    }
    while (plant_dt_ != 0 && now >= plant_time_ + plant_dt_) {
        plant_time_ += plant_dt_;
        cage_.step_plant(plant_dt_);
    }
    const engine::PendingInterrupt pending = engine::pending_interrupt(cage_, board_);
    return {pending.level, pending.vector};
}

}  // namespace mitpar::test

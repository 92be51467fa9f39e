#include "host_sim/emulated/emulated_cage.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "board/ironics_iv3201a/board_table.hpp"

#include "toolchain/srec/reader.hpp"

namespace mitpar::emulated {

using hal::BoardId;

EmulatedCage::EmulatedCage(const plant::PlantConfig& plant, std::uint64_t seed,
                           engine::SimTime plant_dt)
    : cage_(plant, seed), plant_dt_(plant_dt), next_plant_(plant_dt) {
    if (plant_dt == 0 || plant_dt % kQuantum != 0) {
        throw std::invalid_argument("emulated cage: the plant step of " + std::to_string(plant_dt) +
                                    " ns is not a whole number of " + std::to_string(kQuantum) +
                                    " ns quanta");
    }
    for (unsigned b = 0; b < hal::kBoardCount; ++b) {
        cpus_[b] = std::make_unique<EmulatedCpu>(static_cast<BoardId>(b), cage_, memory_);
    }
}

void EmulatedCage::boot(BoardId board, const std::string& srec_path) {
    const srec::Image image = srec::read_image_file(srec_path);
    EmulatedCpu& target = cpu(board);
    try {
        start_cpu(board, target.load(image));
    } catch (const std::exception& e) {
        throw std::runtime_error(srec_path + ": " + e.what());
    }
}

void EmulatedCage::start_cpu(BoardId board, std::uint32_t entry) {
    EmulatedCpu& target = cpu(board);
    target.start(entry);
    clock_offset_[hal::index_of(board)] =
        cage_.now() / kQuantum * kClocksPerQuantum - target.stats().cycles;
}

void EmulatedCage::start_in_monitor(BoardId board) {
    namespace iv = board::iv3201a;
    constexpr std::uint32_t kLoadBase = iv::kRamBase + iv::kMonitorSize;
    EmulatedCpu& target = cpu(board);
    monitors_[hal::index_of(board)] = std::make_unique<RomMonitor>(
        load::MonitorDialogue{},
        RomMonitor::LoadableRam{kLoadBase, iv::kDpramWindowBase - kLoadBase},
        [&target](std::uint32_t address, std::span<const std::uint8_t> bytes) {
            target.load(address, bytes);
        });
}

bool EmulatedCage::in_monitor(BoardId board) const {
    const RomMonitor* board_monitor = monitor(board);
    return board_monitor != nullptr && board_monitor->in_monitor();
}

void EmulatedCage::receive(BoardId board, std::string_view bytes) {
    const unsigned b = hal::index_of(board);
    RomMonitor* board_monitor = monitors_[b].get();
    // One byte at a time while the monitor has the console: what follows its G is the
    // image's.
    while (!bytes.empty() && board_monitor != nullptr && board_monitor->in_monitor()) {
        board_monitor->receive(bytes.substr(0, 1));
        bytes.remove_prefix(1);
        collect_console(b);
        if (const std::optional<std::uint32_t> entry = board_monitor->take_start()) {
            start_cpu(board, *entry);
        }
    }
    if (!bytes.empty()) {
        cage_.console(board).push_input(std::string(bytes));
    }
}

std::string EmulatedCage::take_console_output(BoardId board) {
    const unsigned b = hal::index_of(board);
    collect_console(b);
    return std::exchange(console_output_[b], {});
}

void EmulatedCage::collect_console(unsigned board) {
    // Positions count every character the DUART sent, discarded ones too.
    const devices::Mc68681Model& duart = cage_.console(static_cast<BoardId>(board));
    const std::size_t from = std::max(duart_collected_[board], duart.discarded());
    console_output_[board].append(duart.transmitted(), from - duart.discarded());
    duart_collected_[board] = duart.discarded() + duart.transmitted().size();
    if (monitors_[board]) {
        console_output_[board] += monitors_[board]->take_output();
    }
}

void EmulatedCage::run_for(engine::SimTime duration) {
    const engine::SimTime end = cage_.now() + duration;
    while (cage_.now() < end) {
        run_quantum();
    }
}

void EmulatedCage::run_quantum() {
    const engine::SimTime quantum_end = cage_.now() + kQuantum;
    const std::uint64_t clocks_at_end = quantum_end / kQuantum * kClocksPerQuantum;
    for (unsigned b = 0; b < hal::kBoardCount; ++b) {
        EmulatedCpu& cpu = *cpus_[b];
        const std::uint64_t end = clocks_at_end - clock_offset_[b];
        const std::uint64_t used = cpu.stats().cycles;
        if (stalled_[b]) {
            clock_offset_[b] += kClocksPerQuantum;
            continue;
        }
        if (cpu.running() && used < end) {
            cpu.run(end - used);
            const bool back_in_monitor = cpu.state() == CpuState::kReturnedToMonitor ||
                                         cpu.state() == CpuState::kMonitorCaughtVector;
            if (back_in_monitor && monitors_[b]) {
                collect_console(b);
                monitors_[b]->reenter();
                collect_console(b);
            }
        }
    }
    cage_.advance_to(quantum_end);
    // The plant steps at the end of its period, before the quantum that follows reads
    // the encoders, as the native scheduler steps it first at its instant.
    while (next_plant_ <= quantum_end) {
        cage_.step_plant(plant_dt_);
        next_plant_ += plant_dt_;
    }
}

void EmulatedCage::type(BoardId board, const std::string& line) {
    receive(board, line + "\r");
}

}  // namespace mitpar::emulated

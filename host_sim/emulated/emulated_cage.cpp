#include "host_sim/emulated/emulated_cage.hpp"

#include <stdexcept>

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
        target.start(target.load(image));
        clock_offset_[hal::index_of(board)] =
            cage_.now() / kQuantum * kClocksPerQuantum - target.stats().cycles;
    } catch (const std::exception& e) {
        throw std::runtime_error(srec_path + ": " + e.what());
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
        if (cpu.running() && used < end) {
            cpu.run(end - used);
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
    cage_.console(board).push_input(line + "\r");
}

}  // namespace mitpar::emulated

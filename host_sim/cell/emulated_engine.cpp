#include "host_sim/cell/emulated_engine.hpp"

#include <utility>

#include "firmware/force_io/force_io_image.hpp"
#include "firmware/servo/axis_config.hpp"
#include "hal/messaging/shared_block.hpp"
#include "host_sim/emulated/cage_memory.hpp"
#include "host_sim/emulated/timing_report.hpp"

namespace mitpar::cell {

using engine::RunResult;
using engine::SimTime;
using engine::StopReason;
using hal::BoardId;

std::filesystem::path image_file(const std::filesystem::path& images, BoardId board) {
    return images / (std::string(hal::to_string(board)) + ".srec");
}

EmulatedEngine::EmulatedEngine(const plant::PlantConfig& plant, std::uint64_t seed,
                               const std::filesystem::path& images)
    : cage_(plant, seed), faults_(seed) {
    for (const BoardId board : hal::kBoards) {
        cage_.boot(board, image_file(images, board).string());
    }
}

hal::SharedWindow EmulatedEngine::host_view_of_memory_board() {
    return emulated::host_view(cage_.memory().memory_board());
}

bool EmulatedEngine::ready(BoardId board) const {
    return cage_.cpu(board).running() && emulated::load_be32(cage_.memory().dpram(board).bytes(),
                                                             0) == hal::messaging::kBlockMagic;
}

RunResult EmulatedEngine::halted() {
    for (const BoardId board : hal::kBoards) {
        emulated::EmulatedCpu& cpu = cage_.cpu(board);
        if (!cpu.running()) {
            return {StopReason::kStalled, cage_.now(), board,
                    std::string("the ") + hal::to_string(board) + " CPU stopped (" +
                        emulated::to_string(cpu.state()) + ")" +
                        (cpu.fault().empty() ? "" : ": " + cpu.fault())};
        }
    }
    return {StopReason::kTimeLimit, cage_.now(), BoardId::kServo, {}};
}

RunResult EmulatedEngine::run_until(SimTime limit, engine::Scheduler::StopCondition condition,
                                    void* context) {
    while (cage_.now() < limit) {
        const SimTime quantum_end = cage_.now() + emulated::EmulatedCage::kQuantum;
        if (faults_.next_time() < quantum_end) {
            faults_.apply_due(quantum_end - 1, cage_.cage(), stalled_, trace_);
            for (const BoardId board : hal::kBoards) {
                cage_.set_stalled(board, stalled_[hal::index_of(board)]);
            }
        }
        cage_.run_quantum();
        faults_.after_image_code(cage_.now(), trace_);
        if (RunResult stop = halted(); stop.reason != StopReason::kTimeLimit) {
            return stop;
        }
        if (condition != nullptr && condition(context)) {
            return {StopReason::kCondition, cage_.now(), BoardId::kServo, {}};
        }
    }
    return {StopReason::kTimeLimit, cage_.now(), BoardId::kServo, {}};
}

std::string EmulatedEngine::timing_json() {
    emulated::TickPeriods periods;
    periods.servo_us =
        static_cast<unsigned>(firmware::servo::default_servo_config().tick_period_us);
    periods.force_io_us =
        static_cast<unsigned>(firmware::force_io::ForceIoImageConfig{}.tick_period);
    return emulated::timing_report_json(cage_, periods);
}

EngineFactory emulated_engine(std::filesystem::path images) {
    return [images = std::move(images)](const plant::PlantConfig& plant, std::uint64_t seed) {
        return std::make_unique<EmulatedEngine>(plant, seed, images);
    };
}

}  // namespace mitpar::cell

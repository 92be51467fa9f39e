#include "host_sim/cell/emulated_engine.hpp"

#include <utility>

#include "firmware/force_io/force_io_image.hpp"
#include "firmware/servo/axis_config.hpp"
#include "hal/messaging/shared_block.hpp"
#include "host_sim/emulated/cage_memory.hpp"
#include "host_sim/emulated/decision_timing.hpp"
#include "host_sim/emulated/timing_report.hpp"
#include "toolchain/elf/symbol_table.hpp"

namespace mitpar::cell {

using engine::RunResult;
using engine::SimTime;
using engine::StopReason;
using hal::BoardId;

namespace {

// learner::best_move(const StateTable&, const StateKey&, Random&), as the m68k-elf
// compiler names it (the Itanium C++ ABI's mangling).
constexpr const char* kBestMove =
    "_ZN6mitpar7learner9best_moveERKNS0_10StateTableERKNS0_8StateKeyERNS0_6RandomE";

}  // namespace

std::filesystem::path image_file(const std::filesystem::path& images, BoardId board) {
    return images / (std::string(hal::to_string(board)) + ".srec");
}

EmulatedEngine::EmulatedEngine(const plant::PlantConfig& plant, std::uint64_t seed,
                               const std::filesystem::path& images)
    : cage_(plant, seed), images_(images), faults_(seed) {
    for (const BoardId board : hal::kBoards) {
        cage_.boot(board, image_file(images, board).string());
    }
    std::filesystem::path elf = image_file(images, BoardId::kLearner);
    elf.replace_extension(".elf");
    try {
        const elf::SymbolTable symbols = elf::SymbolTable::read(elf.string());
        decisions_ = std::make_unique<emulated::CallTiming>(cage_.cpu(BoardId::kLearner),
                                                            symbols.address_of(kBestMove));
    } catch (const elf::ElfError& e) {
        decisions_note_ = std::string("not timed in this run: ") + e.what();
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

std::string EmulatedEngine::timing_json(std::size_t table_states) {
    emulated::TickPeriods periods;
    periods.servo_us =
        static_cast<unsigned>(firmware::servo::default_servo_config().tick_period_us);
    periods.force_io_us =
        static_cast<unsigned>(firmware::force_io::ForceIoImageConfig{}.tick_period);
    emulated::DecisionReport decision;
    decision.table_states = table_states;
    if (decisions_) {
        decision.in_run = decisions_->calls();
    } else {
        decision.notes.push_back(decisions_note_);
    }
    const std::filesystem::path probe = images_ / "probes" / "decision_probe.srec";
    std::filesystem::path probe_elf = probe;
    probe_elf.replace_extension(".elf");
    try {
        const emulated::DecisionTiming timing =
            emulated::time_decisions(probe.string(), probe_elf.string());
        for (const emulated::TableDecisions& table : timing.tables) {
            decision.at_table_size.emplace_back(table.table_size, table.decision());
        }
    } catch (const std::exception& e) {  // no probe beside the images, or it failed
        decision.notes.push_back(std::string("no decision probe figures: ") + e.what());
    }
    return emulated::timing_report_json(cage_, periods, decision);
}

EngineFactory emulated_engine(std::filesystem::path images) {
    return [images = std::move(images)](const plant::PlantConfig& plant, std::uint64_t seed) {
        return std::make_unique<EmulatedEngine>(plant, seed, images);
    };
}

}  // namespace mitpar::cell

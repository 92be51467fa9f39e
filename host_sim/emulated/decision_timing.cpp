#include "host_sim/emulated/decision_timing.hpp"

#include <unicorn/unicorn.h>

#include <algorithm>
#include <stdexcept>

#include "firmware/probes/decision_probe_marks.hpp"
#include "hal/board_id.hpp"
#include "host_sim/emulated/emulated_cage.hpp"
#include "host_sim/plant/presets.hpp"
#include "toolchain/elf/symbol_table.hpp"

namespace mitpar::emulated {

namespace {

using firmware::probes::TimedWork;

struct Interval {
    TimedWork work;
    std::uint32_t table_size;
    std::uint64_t clocks;
    std::uint64_t instructions;
};

// The begin and end marks as the watches see them; a mark out of turn is noted, not
// thrown (the watches run inside the emulation).
class MarkRecorder {
  public:
    void begin(EmulatedCpu& cpu) {
        if (open_) {
            error_ = "a begin mark came before the previous one's end";
        }
        const std::uint32_t sp = cpu.reg(UC_M68K_REG_A7);
        open_ = true;
        try {
            work_ = static_cast<TimedWork>(cpu.read_long(sp + 4));
            table_size_ = cpu.read_long(sp + 8);
        } catch (const std::out_of_range& error) {
            error_ = std::string("the begin mark's arguments: ") + error.what();
        }
        const CpuStats& stats = cpu.stats();
        clocks_ = stats.cycles;
        instructions_ = stats.instructions;
    }
    void end(EmulatedCpu& cpu) {
        if (!open_) {
            error_ = "an end mark came without a begin";
            return;
        }
        open_ = false;
        const CpuStats& stats = cpu.stats();
        intervals_.push_back(
            {work_, table_size_, stats.cycles - clocks_, stats.instructions - instructions_});
    }
    const std::vector<Interval>& intervals() const { return intervals_; }
    const std::string& error() const { return error_; }

  private:
    bool open_ = false;
    TimedWork work_ = TimedWork::kMarksOnly;
    std::uint32_t table_size_ = 0;
    std::uint64_t clocks_ = 0;
    std::uint64_t instructions_ = 0;
    std::vector<Interval> intervals_;
    std::string error_;
};

TableDecisions& table_of(std::vector<TableDecisions>& tables, std::uint32_t size) {
    for (TableDecisions& t : tables) {
        if (t.table_size == size) {
            return t;
        }
    }
    tables.push_back({});
    tables.back().table_size = size;
    return tables.back();
}

DecisionTiming figures_of(const std::vector<Interval>& intervals, const std::string& image) {
    DecisionTiming timing;
    bool marks_seen = false;
    for (const Interval& i : intervals) {
        if (i.work != TimedWork::kMarksOnly) {
            continue;
        }
        timing.marks.add(i.clocks, i.instructions);
        timing.marks_clocks = marks_seen ? std::min(timing.marks_clocks, i.clocks) : i.clocks;
        timing.marks_instructions =
            marks_seen ? std::min(timing.marks_instructions, i.instructions) : i.instructions;
        marks_seen = true;
    }
    if (!marks_seen) {
        throw std::runtime_error(image + ": the decision probe timed its marks alone not once");
    }
    for (const Interval& i : intervals) {
        if (i.work == TimedWork::kMarksOnly) {
            continue;
        }
        // The marks' cost is in every interval: an interval shorter than it is not work.
        const std::uint64_t clocks =
            i.clocks > timing.marks_clocks ? i.clocks - timing.marks_clocks : 0;
        const std::uint64_t instructions = i.instructions > timing.marks_instructions
                                               ? i.instructions - timing.marks_instructions
                                               : 0;
        TableDecisions& table = table_of(timing.tables, i.table_size);
        switch (i.work) {
            case TimedWork::kKnownState:
                table.known_state.add(clocks, instructions);
                break;
            case TimedWork::kNewState:
                table.new_state.add(clocks, instructions);
                break;
            case TimedWork::kBranchPoint:
                table.branch_point.add(clocks, instructions);
                break;
            case TimedWork::kMarksOnly:
                break;
            default:
                throw std::runtime_error(image + ": the decision probe marked work " +
                                         std::to_string(static_cast<std::uint32_t>(i.work)) +
                                         ", which is not a TimedWork");
        }
    }
    return timing;
}

}  // namespace

ClockFigures TableDecisions::decision() const {
    ClockFigures both = known_state;
    both.add(new_state);
    return both;
}

const TableDecisions* DecisionTiming::at(std::uint32_t table_size) const {
    for (const TableDecisions& t : tables) {
        if (t.table_size == table_size) {
            return &t;
        }
    }
    return nullptr;
}

DecisionTiming time_decisions(const std::string& srec_path, const std::string& elf_path) {
    const elf::SymbolTable symbols = elf::SymbolTable::read(elf_path);
    const std::uint32_t begin_at = symbols.address_of(firmware::probes::kDecisionBeginMark);
    const std::uint32_t end_at = symbols.address_of(firmware::probes::kDecisionEndMark);

    // The learner board, as the learner image runs; the plant only stands by.
    constexpr hal::BoardId kBoard = hal::BoardId::kLearner;
    EmulatedCage cell(plant::preset("coke_can"), 1);
    cell.boot(kBoard, srec_path);
    MarkRecorder marks;
    EmulatedCpu& cpu = cell.cpu(kBoard);
    cpu.watch(begin_at, [&marks](EmulatedCpu& c) { marks.begin(c); });
    cpu.watch(end_at, [&marks](EmulatedCpu& c) { marks.end(c); });
    constexpr engine::SimTime kLimit = kDecisionProbeTimeLimitSeconds * engine::kSecond;
    while (cpu.running() && cell.now() < kLimit) {
        cell.run_for(100 * engine::kMillisecond);
    }
    const std::string console = cell.console(kBoard);
    const auto failed = [&](const std::string& what) {
        return std::runtime_error(srec_path + ": " + what + "; its console:\n" + console);
    };
    if (cpu.running()) {
        throw failed("the decision probe had not finished after " +
                     std::to_string(kDecisionProbeTimeLimitSeconds) + " s simulated");
    }
    if (cpu.state() != CpuState::kReturnedToMonitor) {
        throw failed(std::string("the decision probe's CPU ") + to_string(cpu.state()) + " " +
                     cpu.fault());
    }
    if (console.find("image finished (status 0)") == std::string::npos) {
        throw failed("the decision probe did not finish with status 0");
    }
    if (!marks.error().empty()) {
        throw failed(marks.error());
    }
    DecisionTiming timing = figures_of(marks.intervals(), srec_path);
    timing.console = console;
    return timing;
}

}  // namespace mitpar::emulated

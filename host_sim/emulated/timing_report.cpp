#include "host_sim/emulated/timing_report.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>

#include "board/cage/cage_table.hpp"
#include "board/ironics_iv3201a/board_table.hpp"

namespace mitpar::emulated {

namespace {

using hal::BoardId;
using Json = nlohmann::ordered_json;

constexpr double kClocksPerMicrosecond = EmulatedCage::kCpuClockHz / 1e6;

Json rounded(double value, int digits = 4) {
    const double scale = std::pow(10.0, digits);
    return std::round(value * scale) / scale;
}

std::string hex_vector(unsigned vector) {
    char text[8];
    std::snprintf(text, sizeof text, "0x%02X", vector);
    return text;
}

Json mean_max(std::uint64_t total, std::uint64_t max, std::uint64_t runs) {
    return {{"mean", runs == 0 ? Json(nullptr) : rounded(static_cast<double>(total) / runs, 1)},
            {"max", max}};
}

Json interrupt_entry(const InterruptTiming::Handler& h, unsigned vector,
                     const std::optional<InterruptSource>& source, double seconds) {
    Json entry;
    entry["vector"] = hex_vector(vector);
    entry["source"] = source ? source->name : "unexpected";
    entry["runs"] = h.runs;
    entry["runs_per_second"] =
        seconds > 0.0 ? rounded(static_cast<double>(h.runs) / seconds, 1) : Json(nullptr);
    entry["instructions"] = mean_max(h.instructions, h.max_instructions, h.runs);
    entry["cycles"] = mean_max(h.cycles, h.max_cycles, h.runs);
    entry["worst_case_cycles"] = mean_max(h.worst_case_cycles, h.max_worst_case_cycles, h.runs);
    if (source && source->period_us != 0 && h.runs != 0) {
        const double period = source->period_us * kClocksPerMicrosecond;
        entry["period_us"] = source->period_us;
        entry["share_of_period"] = {
            {"mean", rounded(static_cast<double>(h.cycles) / h.runs / period)},
            {"max", rounded(static_cast<double>(h.max_cycles) / period)},
            {"worst_case_max", rounded(static_cast<double>(h.max_worst_case_cycles) / period)}};
    }
    return entry;
}

Json image_entry(EmulatedCage& cage, BoardId board, const TickPeriods& periods, double seconds) {
    EmulatedCpu& cpu = cage.cpu(board);
    const CpuStats& stats = cpu.stats();
    const InterruptTiming& timing = cpu.interrupt_timing();
    Json image;
    image["board"] = hal::to_string(board);
    image["instructions"] = stats.instructions;
    image["cycles"] = stats.cycles;
    image["worst_case_cycles"] = stats.worst_case_cycles;
    image["untimed_instructions"] = stats.unknown_instructions;
    image["stack"] = {{"high_water_bytes", cpu.stack_high_water()},
                      {"size_bytes", board::iv3201a::kStackSize}};
    image["interrupt_latency_max"] = {
        {"cycles", timing.max_latency_cycles()},
        {"us",
         rounded(static_cast<double>(timing.max_latency_cycles()) / kClocksPerMicrosecond, 1)}};
    image["interrupt_nesting_max"] = timing.max_depth();
    Json interrupts = Json::array();
    for (unsigned vector = 0; vector < InterruptTiming::kVectors; ++vector) {
        const InterruptTiming::Handler& h = timing.handler(vector);
        if (h.runs != 0) {
            interrupts.push_back(
                interrupt_entry(h, vector, interrupt_source(board, vector, periods), seconds));
        }
    }
    image["interrupts"] = interrupts;
    return image;
}

Json figures(const ClockFigures& f) {
    const double us = 1.0 / kClocksPerMicrosecond;
    return {{"runs", f.runs},
            {"instructions",
             {{"mean", rounded(f.mean_instructions(), 1)}, {"max", f.max_instructions}}},
            {"cycles", {{"mean", rounded(f.mean_clocks(), 1)}, {"max", f.max_clocks}}},
            {"us",
             {{"mean", rounded(f.mean_clocks() * us, 1)},
              {"max", rounded(static_cast<double>(f.max_clocks) * us, 1)}}}};
}

Json decision_entry(const DecisionReport& decision) {
    Json entry;
    entry["function"] = "learner::best_move (lookup and best move)";
    if (decision.in_run) {
        Json run = figures(*decision.in_run);
        run["table_states_at_end"] = decision.table_states;
        entry["in_this_run"] = run;
    }
    Json sizes = Json::array();
    for (const auto& [size, f] : decision.at_table_size) {
        Json at = figures(f);
        at["table_states"] = size;
        sizes.push_back(at);
    }
    if (!sizes.empty()) {
        entry["decision_probe"] = sizes;
    }
    if (!decision.notes.empty()) {
        entry["notes"] = decision.notes;
    }
    return entry;
}

}  // namespace

std::optional<InterruptSource> interrupt_source(BoardId board, unsigned vector,
                                                const TickPeriods& periods) {
    namespace cage = board::cage;
    const InterruptSource sources[] = {
        {BoardId::kServo, cage::kServoTickConfig.vector, "servo tick (MVME340 timer)",
         periods.servo_us},
        {BoardId::kForceIo, cage::kForceIoTickConfig.vector, "force/IO tick (MVME340 timer)",
         periods.force_io_us},
        {BoardId::kForceIo, cage::kJr3PortConfig.vector, "JR3 port word (MVME340 port)", 0},
        {BoardId::kServo, board::iv3201a::mailbox::kVector, "mailbox doorbell", 0},
        {BoardId::kForceIo, board::iv3201a::mailbox::kVector, "mailbox doorbell", 0},
        {BoardId::kLearner, board::iv3201a::mailbox::kVector, "mailbox doorbell", 0},
    };
    for (const InterruptSource& source : sources) {
        if (source.board == board && source.vector == vector) {
            return source;
        }
    }
    return std::nullopt;
}

TickShare servo_tick_worst_share(const EmulatedCage& cage, unsigned servo_period_us) {
    const InterruptTiming::Handler& tick =
        cage.cpu(BoardId::kServo).interrupt_timing().handler(board::cage::kServoTickConfig.vector);
    const double period = servo_period_us * kClocksPerMicrosecond;
    if (period == 0.0) {
        return {};
    }
    return {static_cast<double>(tick.max_cycles) / period,
            static_cast<double>(tick.max_worst_case_cycles) / period};
}

std::string timing_report_json(EmulatedCage& cage, const TickPeriods& periods,
                               const DecisionReport& decision) {
    const double seconds = static_cast<double>(cage.now()) / engine::kSecond;
    Json report;
    report["cpu_clock_hz"] = EmulatedCage::kCpuClockHz;
    report["simulated_seconds"] = rounded(seconds, 3);
    const TickShare tick = servo_tick_worst_share(cage, periods.servo_us);
    report["servo_tick_max_share_of_period"] = {{"cache_case", rounded(tick.cache)},
                                                {"worst_case", rounded(tick.worst)}};
    Json images = Json::array();
    for (const BoardId board : hal::kBoards) {
        images.push_back(image_entry(cage, board, periods, seconds));
    }
    report["images"] = images;
    report["learner_decision"] = decision_entry(decision);
    return report.dump(2) + "\n";
}

}  // namespace mitpar::emulated

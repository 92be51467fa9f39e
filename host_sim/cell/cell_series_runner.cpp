#include "host_sim/cell/cell_series_runner.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

#include "firmware/learner/config_keys.hpp"
#include "firmware/learner/learner_service.hpp"
#include "firmware/learner/names.hpp"
#include "host_sim/cell/cell_operator.hpp"
#include "host_sim/cell/native_engine.hpp"
#include "host_sim/plant/rng.hpp"
#include "learner/state_table.hpp"
#include "learner/table_text_format.hpp"

namespace mitpar::cell {

namespace fl = firmware::learner;
using hal::BoardId;

namespace {

// Hands the log to the observer with series-wide numbers and times, and counts results.
class Forwarder final : public AssemblyLogListener {
  public:
    Forwarder(Cell& cell, series::SeriesObserver& out)
        : cell_(cell), out_(out), began_(cell.now()) {}

    void on_assembly(const protocol::AssemblyRecord& record) override {
        protocol::AssemblyRecord shifted = record;
        shifted.number += offset_;
        if (record.outcome != protocol::AssemblyOutcome::kStarted) {
            ++results_;
            last_ = shifted;
        }
        out_.on_assembly(shifted, elapsed_us());
    }
    void on_branch_point(const protocol::BranchPointRecord& point) override {
        protocol::BranchPointRecord shifted = point;
        shifted.assembly += offset_;
        out_.on_branch_point(shifted);
    }

    void set_offset(std::uint32_t offset) { offset_ = offset; }
    std::uint32_t results() const { return results_; }
    const protocol::AssemblyRecord& last() const { return last_; }
    std::uint64_t elapsed_us() const { return (cell_.now() - began_) / engine::kMicrosecond; }

  private:
    Cell& cell_;
    series::SeriesObserver& out_;
    engine::SimTime began_;
    std::uint32_t offset_ = 0;
    std::uint32_t results_ = 0;
    protocol::AssemblyRecord last_{};
};

// A peg wedged in this many assemblies in a row is no wedge a person's hands fix: the
// series ends there.
constexpr std::uint32_t kWedgesInARow = 3;
// The learner's seed after the n-th restart of a phase (a stream apart from the phases').
constexpr std::uint64_t kRestartStream = 0x57A27000;

// The learner's keys for one phase and those it holds: a restart after a freed peg sets a
// new seed, so the restarted `start`, numbering from 1 again, draws no moves it drew.
struct PhaseSetting {
    fl::Parameters& want;
    fl::Parameters& held;
    std::uint64_t seed;  // the phase's
};

// Frees wedged pegs as a person would, and keeps count.
class WedgeTally {
  public:
    explicit WedgeTally(series::SeriesObserver& observer) : observer_(observer) {}

    // The learner stopped with the peg wedged after assembly `last` (the last finished,
    // series-wide). Frees it and returns true, or returns false with stop.message set if
    // the peg wedged in kWedgesInARow assemblies in a row.
    bool free(Cell& cell, std::uint32_t last, std::uint64_t sim_us, const std::string& how,
              Stop& stop) {
        in_a_row_ = freed_ > 0 && last == last_ + 1 ? in_a_row_ + 1 : 1;
        last_ = last;
        if (in_a_row_ >= kWedgesInARow) {
            stop.message = "the peg wedged in " + std::to_string(in_a_row_) +
                           " assemblies in a row (" + std::to_string(last + 1 - in_a_row_) +
                           " to " + std::to_string(last) +
                           "): freeing it by hand does not clear what wedges it (servo " +
                           status_lines(cell, BoardId::kServo, "trip") + "; force_io " +
                           status_lines(cell, BoardId::kForceIo, "overload") + ")";
            return false;
        }
        free_wedged_peg(cell);
        ++freed_;
        char when[32];
        std::snprintf(when, sizeof when, "%.3f", static_cast<double>(sim_us) / 1e6);
        observer_.on_operator("sim " + std::string(when) + " s: after assembly " +
                              std::to_string(last) + " the peg stayed wedged (" + how +
                              "); freed by hand, force_io acknowledged, servo reset, "
                              "a new part presented");
        return true;
    }
    std::uint32_t freed() const { return freed_; }

  private:
    series::SeriesObserver& observer_;
    std::uint32_t freed_ = 0;
    std::uint32_t in_a_row_ = 0;
    std::uint32_t last_ = 0;
};

bool run_phase(Cell& cell, Forwarder& forwarder, std::uint32_t count, engine::SimTime limit,
               PhaseSetting setting, WedgeTally& wedges, Stop& stop) {
    const std::uint32_t target = forwarder.results() + count;
    type(cell, "start " + std::to_string(count));
    std::uint64_t restarts = 0;
    while (forwarder.results() < target) {
        const std::uint32_t seen = forwarder.results();
        Attention attention = Attention::kNone;
        const engine::RunResult result = run_attended(
            cell, cell.now() + limit, [&] { return forwarder.results() != seen; }, &attention);
        const bool learner_stopped = attention == Attention::kLearnerStopped;
        if (attention == Attention::kPegStuck) {
            // No withdraw can start: the operator ends the learner's wait, then frees it.
            cell.command(BoardId::kLearner, "stop");
        }
        if (attention == Attention::kPegStuck ||
            (learner_stopped && peg_wedged(cell.command(BoardId::kLearner, "status")))) {
            const std::string how =
                learner_stopped ? "every one of " + std::to_string(fl::kMaxWithdrawOverloads) +
                                      " withdraws overloaded"
                                : "the sensor overloaded again after each of " +
                                      std::to_string(kResetsForAStuckPeg) + " servo resets";
            if (!wedges.free(cell, forwarder.results(), forwarder.elapsed_us(), how, stop)) {
                return false;
            }
            // The rest of the phase, numbered on from the assemblies done.
            setting.want.settings.seed =
                plant::derive_seed(setting.seed, kRestartStream + ++restarts) & 0xFFFFFFFFu;
            configure(cell, setting.want, setting.held);
            forwarder.set_offset(forwarder.results());
            type(cell, "start " + std::to_string(target - forwarder.results()));
            continue;
        }
        if (learner_stopped) {
            stop.message = "the learner stopped the series after assembly " +
                           std::to_string(forwarder.results()) + " (" +
                           status_lines(cell, BoardId::kLearner, "stopped") + "; servo " +
                           status_lines(cell, BoardId::kServo, "trip") + ")";
            return false;
        }
        if (result.reason == engine::StopReason::kTimeLimit) {
            stop.message = "assembly " + std::to_string(forwarder.results() + 1) +
                           " did not finish within " + std::to_string(limit / engine::kSecond) +
                           " s of simulated time (learner " +
                           status_lines(cell, BoardId::kLearner, "series") + "; " +
                           status_lines(cell, BoardId::kLearner, "branch") + "; servo " +
                           status_lines(cell, BoardId::kServo, "move") + "; force_io " +
                           status_lines(cell, BoardId::kForceIo, "settle") + ")";
            return false;
        }
        if (result.reason != engine::StopReason::kCondition) {
            stop.cell_stopped = true;
            stop.message = result.message;
            return false;
        }
        if (forwarder.last().outcome == protocol::AssemblyOutcome::kAborted &&
            forwarder.last().reason == protocol::AssemblyReason::kForceOverload) {
            attend_to_cell(cell);
        }
        // A fault abort ends the learner's series: the cell needs the operator.
        if (forwarder.last().outcome == protocol::AssemblyOutcome::kAborted &&
            forwarder.results() < target && learner_idle(cell)) {
            stop.message = "the learner ended the series at assembly " +
                           std::to_string(forwarder.last().number) + ": aborted, " +
                           fl::to_string(forwarder.last().reason) + " (servo " +
                           status_lines(cell, BoardId::kServo, "trip") + "; " +
                           status_lines(cell, BoardId::kServo, "move") + "; force_io " +
                           status_lines(cell, BoardId::kForceIo, "overload") + "; " +
                           status_lines(cell, BoardId::kForceIo, "settle") + ")";
            return false;
        }
    }
    return true;
}

void forget_table(Cell& cell) {
    const std::string& prompt = cell.config().prompts[hal::index_of(BoardId::kLearner)];
    cell.command(BoardId::kLearner, "table load", "table> ");
    const std::string answer = cell.command(BoardId::kLearner, "end", prompt);
    if (answer.rfind("error:", 0) == 0) {
        throw CellError("cell: the learner refused to clear its table: " + answer);
    }
}

std::vector<learner::StateEntry> read_table(Cell& cell) {
    const std::string dump = type(cell, "table dump");
    const std::size_t end = dump.rfind("end\n");
    const std::string rows = end == std::string::npos ? dump : dump.substr(0, end);
    const auto table = std::make_unique<learner::LearnerStateTable>();  // large: not on the stack
    const learner::TextResult parsed = learner::parse_table_text(rows.data(), rows.size(), *table);
    if (parsed.status != learner::TextStatus::kOk) {
        throw CellError(std::string("cell: the learner's `table dump` does not parse at line ") +
                        std::to_string(parsed.line) + ": " +
                        learner::text_status_name(parsed.status));
    }
    std::vector<learner::StateEntry> entries;
    for (std::size_t i = 0; i < table->size(); ++i) {
        entries.push_back(table->at(i));
    }
    return entries;
}

}  // namespace

engine::SchedulerConfig series_scheduler() {
    engine::SchedulerConfig config;
    for (engine::SimTime& period : config.background_period) {
        period = engine::kMillisecond;
    }
    return config;
}

CellSeriesRunner::CellSeriesRunner(CellRunnerOptions options) : options_(std::move(options)) {
    if (!options_.engine) {
        options_.engine = native_engine(series_scheduler());
    }
}

series::SeriesOutcome CellSeriesRunner::run(const series::SeriesPlan& plan,
                                            series::SeriesObserver& observer) {
    CellConfig config;
    config.plant = plan.plant;
    config.seed = plan.seed;
    config.engine = options_.engine;
    Cell cell(config);
    Forwarder forwarder(cell, observer);
    cell.set_log_listener(&forwarder);
    cell.set_console_sink([&observer](BoardId board, std::string_view text) {
        observer.on_console(hal::to_string(board), text);
    });
    WedgeTally wedges(observer);

    series::SeriesOutcome outcome;
    Stop stop;
    bool ok = true;
    try {
        fl::Parameters held{};
        std::uint32_t offset = 0;
        for (std::size_t i = 0; ok && i < plan.phases.size(); ++i) {
            const series::SeriesPhase& phase = plan.phases[i];
            fl::Parameters want{phase.learner, plan.service};
            // Each `start` numbers its assemblies from 1: a phase of its own seed keeps the
            // learner's draws of one phase from repeating another's.
            want.settings.seed =
                (i == 0 ? plan.seed : plant::derive_seed(plan.seed, i)) & 0xFFFFFFFFu;
            if (!phase.store_moves) {
                want.config.use_experience = false;
            }
            configure(cell, want, held, i == 0);
            forwarder.set_offset(offset);
            std::string idle_status;
            if (phase.assemblies > 0) {
                ok = run_phase(cell, forwarder, phase.assemblies, options_.assembly_limit,
                               {want, held, want.settings.seed}, wedges, stop) &&
                     await_idle(cell, options_.assembly_limit, stop, &idle_status);
            }
            // The last withdraw of the phase may have left the peg wedged.
            if (ok && peg_wedged(idle_status)) {
                ok = wedges.free(cell, forwarder.results(), forwarder.elapsed_us(),
                                 "every one of " + std::to_string(fl::kMaxWithdrawOverloads) +
                                     " withdraws overloaded",
                                 stop);
            }
            if (ok && !phase.store_moves) {
                forget_table(cell);
            }
            offset += phase.assemblies;
        }
        if (!stop.cell_stopped) {
            if (!ok && !learner_idle(cell)) {
                cell.command(BoardId::kLearner, "stop");
            }
            outcome.table = read_table(cell);
        }
    } catch (const CellError& e) {
        ok = false;
        stop.message = e.what();
    }
    outcome.completed = ok;
    outcome.error = stop.message;
    for (const BoardId board : hal::kBoards) {
        outcome.consoles.push_back({hal::to_string(board), cell.engine().console(board)});
    }
    outcome.pegs_freed = wedges.freed();
    outcome.timing_json = cell.engine().timing_json(outcome.table.size());
    outcome.sim_time_us = forwarder.elapsed_us();
    last_sim_seconds_ = static_cast<double>(outcome.sim_time_us) * 1e-6;
    cell.set_log_listener(nullptr);
    cell.set_console_sink({});
    return outcome;
}

}  // namespace mitpar::cell

#include "host_sim/cell/cell_series_runner.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "firmware/learner/config_keys.hpp"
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

bool run_phase(Cell& cell, Forwarder& forwarder, std::uint32_t count, engine::SimTime limit,
               Stop& stop) {
    const std::uint32_t target = forwarder.results() + count;
    type(cell, "start " + std::to_string(count));
    while (forwarder.results() < target) {
        const std::uint32_t seen = forwarder.results();
        bool learner_stopped = false;
        const engine::RunResult result = run_attended(
            cell, cell.now() + limit, [&] { return forwarder.results() != seen; },
            &learner_stopped);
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
            if (phase.assemblies > 0) {
                ok = run_phase(cell, forwarder, phase.assemblies, options_.assembly_limit, stop) &&
                     await_idle(cell, options_.assembly_limit, stop);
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
    outcome.timing_json = cell.engine().timing_json(outcome.table.size());
    outcome.sim_time_us = forwarder.elapsed_us();
    last_sim_seconds_ = static_cast<double>(outcome.sim_time_us) * 1e-6;
    cell.set_log_listener(nullptr);
    return outcome;
}

}  // namespace mitpar::cell

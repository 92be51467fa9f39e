#include "host_sim/series/series_log.hpp"

namespace mitpar::series {

using protocol::AssemblyOutcome;
using protocol::AssemblyRecord;

learner::AssemblyMetrics metrics_of(const AssemblyRecord& r) {
    learner::AssemblyMetrics m;
    m.necessary_x_moves = r.necessary_x_moves;
    m.total_x_moves = r.total_x_moves;
    m.new_states = r.new_states;
    m.states_visited = r.states_visited;
    m.branch_points = r.branch_points;
    m.outcome = r.outcome == AssemblyOutcome::kInserted ? learner::Outcome::kSuccess
                                                        : learner::Outcome::kFailure;
    return m;
}

void SeriesLog::on_assembly(const AssemblyRecord& record, std::uint64_t sim_time_us) {
    if (!any_) {
        first_time_us_ = sim_time_us;
        any_ = true;
    }
    last_time_us_ = sim_time_us;
    if (record.outcome == AssemblyOutcome::kStarted) {
        started_at_us_ = sim_time_us;
        started_number_ = record.number;
        return;
    }
    std::uint64_t duration = record.sim_duration_us;
    if (duration == 0 && started_at_us_ && started_number_ == record.number) {
        duration = sim_time_us - *started_at_us_;
    }
    started_at_us_.reset();
    records_.push_back(record);
    durations_us_.push_back(duration);
    inserted_ += record.outcome == AssemblyOutcome::kInserted ? 1 : 0;
}

void SeriesLog::on_branch_point(const protocol::BranchPointRecord& record) {
    branch_points_.push_back(record);
}

std::optional<AssemblyOutcome> SeriesLog::outcome_of(std::uint32_t number) const {
    for (auto it = records_.rbegin(); it != records_.rend(); ++it) {
        if (it->number == number) {
            return it->outcome;
        }
    }
    return std::nullopt;
}

std::vector<AssemblyRow> SeriesLog::rows() const {
    std::vector<learner::AssemblyMetrics> metrics;
    metrics.reserve(records_.size());
    for (const AssemblyRecord& r : records_) {
        metrics.push_back(metrics_of(r));
    }
    std::vector<AssemblyRow> rows;
    rows.reserve(records_.size());
    std::size_t counted = 0;  // counted (not zero-move) assemblies before this one
    for (std::size_t i = 0; i < records_.size(); ++i) {
        AssemblyRow row{records_[i], durations_us_[i], std::nullopt, std::nullopt};
        if (!learner::is_zero_move(metrics[i])) {
            learner::PerformanceWindow w;
            if (learner::performance_window(metrics, counted, &w)) {
                if (w.pi1_valid) {
                    row.pi1 = w.pi1;
                }
                if (w.pi2_valid) {
                    row.pi2 = w.pi2;
                }
            }
            ++counted;
        }
        rows.push_back(row);
    }
    return rows;
}

}  // namespace mitpar::series

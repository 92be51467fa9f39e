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
    ++finished_;
    inserted_ += record.outcome == AssemblyOutcome::kInserted ? 1 : 0;
    last_number_ = record.number;
    last_outcome_ = record.outcome;
    waiting_.push_back({record, duration, std::nullopt, std::nullopt});
    waiting_metrics_.push_back(metrics_of(record));
    waiting_counted_ += learner::is_zero_move(waiting_metrics_.back()) ? 0 : 1;
    release();
}

void SeriesLog::release() {
    while (!waiting_.empty()) {
        AssemblyRow& row = waiting_.front();
        const bool counted = !learner::is_zero_move(waiting_metrics_.front());
        if (counted) {
            if (waiting_counted_ < learner::kPerformanceWindow) {
                return;  // its window is not complete yet
            }
            learner::PerformanceWindow w;
            if (learner::performance_window(waiting_metrics_, 0, &w)) {
                if (w.pi1_valid) {
                    row.pi1 = w.pi1;
                }
                if (w.pi2_valid) {
                    row.pi2 = w.pi2;
                }
            }
            --waiting_counted_;
        }
        hand_on(row);
        waiting_.pop_front();
        waiting_metrics_.erase(waiting_metrics_.begin());
    }
}

void SeriesLog::hand_on(const AssemblyRow& row) {
    summary_.add_row(row);
    if (sink_ != nullptr) {
        sink_->on_row(row);
    } else {
        kept_.push_back(row);
    }
}

void SeriesLog::finish() {
    for (const AssemblyRow& row : waiting_) {
        hand_on(row);
    }
    waiting_.clear();
    waiting_metrics_.clear();
    waiting_counted_ = 0;
}

void SeriesLog::on_console(const std::string& board, std::string_view text) {
    if (sink_ == nullptr) {
        consoles_[board].append(text);
    }
}

std::string_view SeriesLog::console(const std::string& board) const {
    const auto found = consoles_.find(board);
    return found == consoles_.end() ? std::string_view{} : std::string_view{found->second};
}

void SeriesLog::on_branch_point(const protocol::BranchPointRecord& record) {
    // Its assembly's finishing record came just before it: that row's position.
    const bool last = finished_ > 0 && record.assembly == last_number_;
    summary_.add_branch_point(record,
                              last ? std::optional<std::size_t>(finished_ - 1) : std::nullopt);
    if (sink_ != nullptr) {
        sink_->on_branch_point(record, outcome_of(record.assembly));
    } else {
        branch_points_.push_back(record);
    }
}

std::optional<AssemblyOutcome> SeriesLog::outcome_of(std::uint32_t number) const {
    if (finished_ > 0 && number == last_number_) {
        return last_outcome_;
    }
    for (auto it = waiting_.rbegin(); it != waiting_.rend(); ++it) {
        if (it->record.number == number) {
            return it->record.outcome;
        }
    }
    for (auto it = kept_.rbegin(); it != kept_.rend(); ++it) {
        if (it->record.number == number) {
            return it->record.outcome;
        }
    }
    return std::nullopt;
}

std::vector<AssemblyRow> SeriesLog::rows() const {
    std::vector<AssemblyRow> rows = kept_;
    rows.insert(rows.end(), waiting_.begin(), waiting_.end());
    return rows;
}

SeriesSummary SeriesLog::summary(std::uint64_t sim_time_us, double wall_seconds) const {
    SummaryBuilder all = summary_;
    for (const AssemblyRow& row : waiting_) {
        all.add_row(row);
    }
    return all.finish(sim_time_us, sim_span_us(), wall_seconds);
}

}  // namespace mitpar::series

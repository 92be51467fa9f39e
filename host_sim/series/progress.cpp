#include "host_sim/series/progress.hpp"

#include <cstdio>
#include <ostream>
#include <vector>

#include "host_sim/series/series_log.hpp"

namespace mitpar::series {

ProgressObserver::ProgressObserver(SeriesObserver& inner, std::uint32_t total, std::ostream& out,
                                   bool in_place)
    : inner_(inner), total_(total), out_(out), in_place_(in_place) {}

void ProgressObserver::on_assembly(const protocol::AssemblyRecord& record,
                                   std::uint64_t sim_time_us) {
    inner_.on_assembly(record, sim_time_us);
    if (record.outcome == protocol::AssemblyOutcome::kStarted) {
        return;
    }
    ++finished_;
    inserted_ += record.outcome == protocol::AssemblyOutcome::kInserted ? 1 : 0;
    recent_.push_back(metrics_of(record));
    recent_counted_ += learner::is_zero_move(recent_.back()) ? 0 : 1;
    while (!recent_.empty() && (learner::is_zero_move(recent_.front()) ||
                                recent_counted_ > learner::kPerformanceWindow)) {
        recent_counted_ -= learner::is_zero_move(recent_.front()) ? 0 : 1;
        recent_.pop_front();
    }
    if (!in_place_ && finished_ % 10 != 0 && finished_ != total_) {
        return;
    }
    char pi1[16] = "--";
    const std::vector<learner::AssemblyMetrics> window(recent_.begin(), recent_.end());
    learner::PerformanceWindow w;
    if (recent_counted_ >= learner::kPerformanceWindow &&
        learner::performance_window(window, 0, &w) && w.pi1_valid) {
        std::snprintf(pi1, sizeof(pi1), "%.2f", w.pi1);
    }
    char line[128];
    std::snprintf(line, sizeof(line), "assembly %u/%u  inserted %u  PI1 %s  sim %.1f s", finished_,
                  total_, inserted_, pi1, static_cast<double>(sim_time_us) / 1e6);
    if (in_place_) {
        out_ << '\r' << line << "\x1b[K" << std::flush;
        pending_newline_ = true;
    } else {
        out_ << line << '\n' << std::flush;
    }
}

void ProgressObserver::on_branch_point(const protocol::BranchPointRecord& record) {
    inner_.on_branch_point(record);
}

void ProgressObserver::on_console(const std::string& board, std::string_view text) {
    inner_.on_console(board, text);
}

void ProgressObserver::on_operator(const std::string& line) {
    inner_.on_operator(line);
    finish();
    out_ << "operator: " << line << '\n' << std::flush;
}

void ProgressObserver::finish() {
    if (pending_newline_) {
        out_ << '\n' << std::flush;
        pending_newline_ = false;
    }
}

}  // namespace mitpar::series

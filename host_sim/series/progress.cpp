#include "host_sim/series/progress.hpp"

#include <cstdio>
#include <ostream>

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
    metrics_.push_back(metrics_of(record));
    if (!in_place_ && finished_ % 10 != 0 && finished_ != total_) {
        return;
    }
    char pi1[16] = "--";
    const std::size_t counted = learner::learning_assemblies(metrics_);
    learner::PerformanceWindow w;
    if (counted >= learner::kPerformanceWindow &&
        learner::performance_window(metrics_, counted - learner::kPerformanceWindow, &w) &&
        w.pi1_valid) {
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

void ProgressObserver::finish() {
    if (pending_newline_) {
        out_ << '\n' << std::flush;
        pending_newline_ = false;
    }
}

}  // namespace mitpar::series

#include "host_sim/series/series_summary.hpp"

#include <algorithm>

#include "host_sim/series/series_log.hpp"

namespace mitpar::series {
namespace {

using protocol::AssemblyOutcome;
using protocol::BranchPointRecord;

std::optional<double> ratio(std::size_t num, std::size_t den) {
    if (den == 0) {
        return std::nullopt;
    }
    return static_cast<double>(num) / static_cast<double>(den);
}

std::optional<double> median(std::vector<std::uint32_t> v) {
    if (v.empty()) {
        return std::nullopt;
    }
    std::sort(v.begin(), v.end());
    const std::size_t mid = v.size() / 2;
    return v.size() % 2 == 1 ? v[mid] : (static_cast<double>(v[mid - 1]) + v[mid]) / 2.0;
}

std::vector<std::int32_t> key_of(const BranchPointRecord& b) {
    const std::size_t n = std::min<std::size_t>(b.key_count, protocol::kBranchKeySlots);
    return {b.key, b.key + n};
}

}  // namespace

void SummaryBuilder::add_row(const AssemblyRow& row) {
    const bool inserted = row.record.outcome == AssemblyOutcome::kInserted;
    inserted_ += inserted ? 1 : 0;
    inserted_after_50_ += inserted && rows_ >= kLaterThan ? 1 : 0;
    ++rows_;
    if (row.pi1) {
        // The first window of the run of windows >= 0.9 that lasts to the end.
        if (*row.pi1 < kConvergedPi1) {
            converged_at_.reset();
        } else if (!converged_at_) {
            converged_at_ = row.record.number;
        }
        if (row.record.number >= kLaterThan) {
            pi1_sum_ += *row.pi1;
            ++pi1_count_;
        }
    }
    state_visits_ += row.record.states_visited;
    last_branch_points_.push_back(row.record.branch_points);
    if (last_branch_points_.size() > kLaterThan) {
        last_branch_points_.pop_front();
    }
}

void SummaryBuilder::add_branch_point(const BranchPointRecord& point,
                                      std::optional<std::size_t> position) {
    const auto [it, fresh] = first_seen_.emplace(key_of(point), position);
    if (!fresh && position && (!it->second || *position < *it->second)) {
        it->second = position;
    }
}

SeriesSummary SummaryBuilder::finish(std::uint64_t sim_time_us, std::uint64_t span_us,
                                     double wall_seconds) const {
    SeriesSummary s;
    s.assemblies = rows_;
    s.success_rate = ratio(inserted_, rows_);
    if (rows_ > kLaterThan) {
        s.success_rate_after_50 = ratio(inserted_after_50_, rows_ - kLaterThan);
    }
    s.converged_at = converged_at_;
    if (pi1_count_ > 0) {
        s.pi1_after_50 = pi1_sum_ / static_cast<double>(pi1_count_);
    }
    s.state_visits = state_visits_;
    s.median_branch_points_last_50 =
        median({last_branch_points_.begin(), last_branch_points_.end()});
    s.distinct_states = first_seen_.size();
    std::size_t early = 0;
    for (const auto& [key, position] : first_seen_) {
        // A point of an assembly with no row counts as after them all.
        early += position.value_or(rows_) < kFirstAssemblies ? 1 : 0;
    }
    s.states_first_seen_in_first_20 = ratio(early, first_seen_.size());
    s.sim_seconds = static_cast<double>(sim_time_us != 0 ? sim_time_us : span_us) / 1e6;
    s.wall_seconds = wall_seconds;
    if (wall_seconds > 0.0) {
        s.speedup = s.sim_seconds / wall_seconds;
    }
    return s;
}

SeriesSummary summarize(const SeriesLog& log, std::uint64_t sim_time_us, double wall_seconds) {
    return log.summary(sim_time_us, wall_seconds);
}

}  // namespace mitpar::series

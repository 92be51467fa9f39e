#include "host_sim/series/series_summary.hpp"

#include <algorithm>
#include <map>
#include <vector>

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

std::optional<std::uint32_t> converged_at(const std::vector<AssemblyRow>& rows) {
    std::optional<std::uint32_t> at;
    for (const AssemblyRow& row : rows) {
        if (!row.pi1) {
            continue;
        }
        if (*row.pi1 < kConvergedPi1) {
            at.reset();
        } else if (!at) {
            at = row.record.number;
        }
    }
    return at;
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

SeriesSummary summarize(const SeriesLog& log, std::uint64_t sim_time_us, double wall_seconds) {
    const std::vector<AssemblyRow> rows = log.rows();
    SeriesSummary s;
    s.assemblies = rows.size();
    s.success_rate = ratio(log.inserted(), rows.size());
    if (rows.size() > kLaterThan) {
        std::size_t inserted = 0;
        for (std::size_t i = kLaterThan; i < rows.size(); ++i) {
            inserted += rows[i].record.outcome == AssemblyOutcome::kInserted ? 1 : 0;
        }
        s.success_rate_after_50 = ratio(inserted, rows.size() - kLaterThan);
    }
    s.converged_at = converged_at(rows);
    double pi1_sum = 0.0;
    std::size_t pi1_count = 0;
    std::vector<std::uint32_t> last_branch_points;
    std::map<std::uint32_t, std::size_t> position_of;  // assembly number -> position
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const AssemblyRow& row = rows[i];
        position_of.emplace(row.record.number, i);
        s.state_visits += row.record.states_visited;
        if (row.pi1 && row.record.number >= kLaterThan) {
            pi1_sum += *row.pi1;
            ++pi1_count;
        }
        if (i + kLaterThan >= rows.size()) {
            last_branch_points.push_back(row.record.branch_points);
        }
    }
    if (pi1_count > 0) {
        s.pi1_after_50 = pi1_sum / static_cast<double>(pi1_count);
    }
    s.median_branch_points_last_50 = median(last_branch_points);

    std::map<std::vector<std::int32_t>, std::size_t> first_seen;  // key -> position
    for (const BranchPointRecord& b : log.branch_points()) {
        const auto p = position_of.find(b.assembly);
        const std::size_t position = p == position_of.end() ? rows.size() : p->second;
        const auto [it, fresh] = first_seen.emplace(key_of(b), position);
        if (!fresh) {
            it->second = std::min(it->second, position);
        }
    }
    s.distinct_states = first_seen.size();
    std::size_t early = 0;
    for (const auto& [key, position] : first_seen) {
        early += position < kFirstAssemblies ? 1 : 0;
    }
    s.states_first_seen_in_first_20 = ratio(early, first_seen.size());

    s.sim_seconds = static_cast<double>(sim_time_us != 0 ? sim_time_us : log.sim_span_us()) / 1e6;
    s.wall_seconds = wall_seconds;
    if (wall_seconds > 0.0) {
        s.speedup = s.sim_seconds / wall_seconds;
    }
    return s;
}

}  // namespace mitpar::series

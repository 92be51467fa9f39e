#include "host_sim/series/learning_axes.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace mitpar::series {
namespace {

std::optional<std::uint32_t> first_window_at_or_above(const std::vector<AssemblyRow>& rows,
                                                      std::uint32_t baseline, double pi1) {
    for (const AssemblyRow& row : rows) {
        if (row.record.number > baseline && row.pi1 && *row.pi1 >= pi1) {
            return row.record.number - baseline;
        }
    }
    return std::nullopt;
}

std::vector<std::int32_t> key_of(const protocol::BranchPointRecord& b) {
    const std::size_t n = std::min<std::size_t>(b.key_count, protocol::kBranchKeySlots);
    return {b.key, b.key + n};
}

std::optional<std::uint64_t> coverage_visits(
    const std::vector<protocol::BranchPointRecord>& branch_points, std::uint32_t baseline,
    double fraction) {
    std::set<std::vector<std::int32_t>> all;
    for (const protocol::BranchPointRecord& b : branch_points) {
        if (b.assembly > baseline) {
            all.insert(key_of(b));
        }
    }
    if (all.empty()) {
        return std::nullopt;
    }
    const auto wanted =
        static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(all.size()) - 1e-9));
    std::set<std::vector<std::int32_t>> seen;
    std::uint64_t visits = 0;
    for (const protocol::BranchPointRecord& b : branch_points) {
        if (b.assembly <= baseline) {
            continue;
        }
        ++visits;
        seen.insert(key_of(b));
        if (seen.size() >= wanted) {
            break;
        }
    }
    return visits;
}

}  // namespace

std::uint32_t baseline_assemblies(const SeriesPlan& plan) {
    std::uint32_t n = 0;
    for (const SeriesPhase& phase : plan.phases) {
        if (phase.store_moves) {
            break;
        }
        n += phase.assemblies;
    }
    return n;
}

LearningAxes learning_axes(const std::vector<AssemblyRow>& rows,
                           const std::vector<protocol::BranchPointRecord>& branch_points,
                           std::uint32_t baseline) {
    LearningAxes a;
    a.learning_assemblies_to_pi1_0_8 = first_window_at_or_above(rows, baseline, 0.8);
    a.learning_assemblies_to_pi1_0_9 = first_window_at_or_above(rows, baseline, 0.9);
    a.coverage_visits_90 = coverage_visits(branch_points, baseline, kCoveredFraction);
    std::uint64_t visits = 0;
    std::size_t assemblies = 0;
    for (const AssemblyRow& row : rows) {
        if (row.record.number > baseline) {
            visits += row.record.states_visited;
            ++assemblies;
        }
    }
    if (assemblies > 0) {
        a.visits_per_assembly = static_cast<double>(visits) / static_cast<double>(assemblies);
    }
    return a;
}

std::vector<std::uint64_t> visits_before(const std::vector<AssemblyRow>& rows) {
    std::vector<std::uint64_t> before;
    before.reserve(rows.size());
    std::uint64_t visits = 0;
    for (const AssemblyRow& row : rows) {
        before.push_back(visits);
        visits += row.record.states_visited;
    }
    return before;
}

}  // namespace mitpar::series

#include "host_sim/series/learning_axes.hpp"

#include <algorithm>
#include <cmath>

namespace mitpar::series {
namespace {

std::vector<std::int32_t> key_of(const protocol::BranchPointRecord& b) {
    const std::size_t n = std::min<std::size_t>(b.key_count, protocol::kBranchKeySlots);
    return {b.key, b.key + n};
}

}  // namespace

void LearningAxesBuilder::add_row(const AssemblyRow& row) {
    if (row.record.number <= baseline_) {
        return;
    }
    const std::uint32_t learning_number = row.record.number - baseline_;
    if (row.pi1 && *row.pi1 >= 0.8 && !to_0_8_) {
        to_0_8_ = learning_number;
    }
    if (row.pi1 && *row.pi1 >= 0.9 && !to_0_9_) {
        to_0_9_ = learning_number;
    }
    row_visits_ += row.record.states_visited;
    ++rows_;
}

void LearningAxesBuilder::add_branch_point(const protocol::BranchPointRecord& point) {
    if (point.assembly <= baseline_) {
        return;
    }
    ++point_visits_;
    first_visit_.emplace(key_of(point), point_visits_);
}

LearningAxes LearningAxesBuilder::finish() const {
    LearningAxes a;
    a.learning_assemblies_to_pi1_0_8 = to_0_8_;
    a.learning_assemblies_to_pi1_0_9 = to_0_9_;
    if (!first_visit_.empty()) {
        // The visit that first saw the wanted-th distinct state, in visit order.
        const auto wanted = static_cast<std::size_t>(
            std::ceil(kCoveredFraction * static_cast<double>(first_visit_.size()) - 1e-9));
        std::vector<std::uint64_t> firsts;
        firsts.reserve(first_visit_.size());
        for (const auto& [key, visit] : first_visit_) {
            firsts.push_back(visit);
        }
        std::sort(firsts.begin(), firsts.end());
        a.coverage_visits_90 = firsts[std::max<std::size_t>(wanted, 1) - 1];
    }
    if (rows_ > 0) {
        a.visits_per_assembly = static_cast<double>(row_visits_) / static_cast<double>(rows_);
    }
    return a;
}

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
    LearningAxesBuilder builder(baseline);
    for (const AssemblyRow& row : rows) {
        builder.add_row(row);
    }
    for (const protocol::BranchPointRecord& point : branch_points) {
        builder.add_branch_point(point);
    }
    return builder.finish();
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

#pragma once
// summary.json's learning figures on the thesis' own axes (§4.2: PI1 against the running
// total of states visited as well as against assemblies; §5.3: convergence "took approximately
// 20-50 assembly trials, or 500 state visits"). The learning phase is every assembly after
// the no-learning baseline (numbers baseline+1..); a learning assembly's number is its
// record number less the baseline, so the first one is 1. Windows are SeriesLog's (20
// counted assemblies, zero-move ones left out, eq. 4.1); a state visit is a branch point.
//   learning_assemblies_to_pi1_0_8  the learning number of the first assembly whose window
//   learning_assemblies_to_pi1_0_9  has PI1 >= 0.8 (0.9); windows starting in the baseline
//                                   are not counted; null if none
//   coverage_visits_90              the learning phase's state visits, in order, up to and
//                                   including the one at which 90% (rounded up) of the
//                                   distinct states it visits had each been visited once;
//                                   null if it visits none
//   visits_per_assembly             the learning phase's state visits / its assemblies
//                                   (zero-move ones included); null if it has none

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "firmware/protocol/messages.hpp"
#include "host_sim/series/assembly_row.hpp"
#include "host_sim/series/series_plan.hpp"

namespace mitpar::series {

inline constexpr double kCoveredFraction = 0.9;

struct LearningAxes {
    std::optional<std::uint32_t> learning_assemblies_to_pi1_0_8;
    std::optional<std::uint32_t> learning_assemblies_to_pi1_0_9;
    std::optional<std::uint64_t> coverage_visits_90;
    std::optional<double> visits_per_assembly;
};

// The leading phases that store no moves (the §4.2 baseline): their assemblies.
std::uint32_t baseline_assemblies(const SeriesPlan& plan);

// The same figures gathered as a series goes: rows in order with their windows, branch
// points as they come. Holds one entry per distinct state, nothing per assembly.
class LearningAxesBuilder {
  public:
    explicit LearningAxesBuilder(std::uint32_t baseline) : baseline_(baseline) {}
    void add_row(const AssemblyRow& row);
    void add_branch_point(const protocol::BranchPointRecord& point);
    LearningAxes finish() const;

  private:
    std::uint32_t baseline_;
    std::optional<std::uint32_t> to_0_8_;
    std::optional<std::uint32_t> to_0_9_;
    std::uint64_t row_visits_ = 0;  // states_visited over the learning rows
    std::size_t rows_ = 0;
    std::uint64_t point_visits_ = 0;  // the learning phase's branch points so far
    // Each distinct state of the learning phase: the visit (1-based) that first saw it.
    std::map<std::vector<std::int32_t>, std::uint64_t> first_visit_;
};

LearningAxes learning_axes(const std::vector<AssemblyRow>& rows,
                           const std::vector<protocol::BranchPointRecord>& branch_points,
                           std::uint32_t baseline);

// State visits before each row's assembly began, from the first assembly (baseline
// included): the visits axis of the plots.
std::vector<std::uint64_t> visits_before(const std::vector<AssemblyRow>& rows);

}  // namespace mitpar::series

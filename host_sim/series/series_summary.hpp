#pragma once
// summary.json's numbers, from a SeriesLog, gathered one row at a time (SummaryBuilder:
// what it holds does not grow with the series, but for one entry per distinct state). Definitions
// (assembly numbers are the records' own, 1-based; "position" is the 0-based order of finishing
// records):
//   assemblies               finished assemblies (inserted, failed or aborted)
//   success_rate             inserted / assemblies (null if none)
//   success_rate_after_50    the same over positions 50.. (assemblies 51..); null if the
//                            series has 50 or fewer
//   converged_at             the number of the first assembly with a PI1 window from which
//                            every later PI1 window is >= 0.9; null if none (or the last
//                            window is below 0.9). Windows: 20 counted assemblies, zero-move
//                            ones left out; assemblies without a full window are skipped
//   learning_assemblies_to_pi1_0_8, learning_assemblies_to_pi1_0_9, coverage_visits_90,
//   visits_per_assembly      the learning figures (learning_axes.hpp); summarize() leaves
//                            them empty, write_series_outputs() and SeriesFiles::finish()
//                            add them for the plan's baseline
//   pi1_after_50             mean PI1 of the windows starting at assemblies numbered >= 50;
//                            null if there are none
//   distinct_states          distinct state keys over all branch points
//   state_visits             sum of states_visited
//   states_first_seen_in_first_20  fraction of those states first visited in positions
//                            0..19; null if no state was visited
//   median_branch_points_last_50   median branch_points of the last min(50, n) assemblies
//                            (zero-move ones included; mean of the middle two if even);
//                            null if none
//   sim_seconds              the runner's simulated series time (the log's span if 0)
//   wall_seconds, speedup    wall-clock time of the run and sim/wall (speedup null if
//                            wall is 0). The only fields that differ between two runs.

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <vector>

#include "firmware/protocol/messages.hpp"
#include "host_sim/series/assembly_row.hpp"
#include "host_sim/series/learning_axes.hpp"

namespace mitpar::series {

class SeriesLog;

inline constexpr double kConvergedPi1 = 0.9;
inline constexpr std::uint32_t kLaterThan = 50;
inline constexpr std::size_t kFirstAssemblies = 20;

struct SeriesSummary {
    std::size_t assemblies = 0;
    std::optional<double> success_rate;
    std::optional<double> success_rate_after_50;
    std::optional<std::uint32_t> converged_at;
    LearningAxes learning;
    std::optional<double> pi1_after_50;
    std::size_t distinct_states = 0;
    std::uint64_t state_visits = 0;
    std::optional<double> states_first_seen_in_first_20;
    std::optional<double> median_branch_points_last_50;
    double sim_seconds = 0.0;
    double wall_seconds = 0.0;
    std::optional<double> speedup;
};

// The summary of rows and branch points handed over as a series goes. Rows come in order
// with their windows; a branch point comes with the position of its assembly's row when
// that is known (it follows its assembly's finishing record).
class SummaryBuilder {
  public:
    void add_row(const AssemblyRow& row);
    void add_branch_point(const protocol::BranchPointRecord& point,
                          std::optional<std::size_t> position);
    std::size_t rows() const { return rows_; }
    // sim_time_us: the runner's simulated time; span_us stands in for it when it is 0.
    SeriesSummary finish(std::uint64_t sim_time_us, std::uint64_t span_us,
                         double wall_seconds) const;

  private:
    std::size_t rows_ = 0;
    std::size_t inserted_ = 0;
    std::size_t inserted_after_50_ = 0;
    std::optional<std::uint32_t> converged_at_;
    double pi1_sum_ = 0.0;
    std::size_t pi1_count_ = 0;
    std::uint64_t state_visits_ = 0;
    std::deque<std::uint32_t> last_branch_points_;  // of the last kLaterThan rows
    // State key -> the earliest position it was seen at; empty: an assembly with no row.
    std::map<std::vector<std::int32_t>, std::optional<std::size_t>> first_seen_;
};

SeriesSummary summarize(const SeriesLog& log, std::uint64_t sim_time_us, double wall_seconds);

}  // namespace mitpar::series

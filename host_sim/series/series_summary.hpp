#pragma once
// summary.json's numbers, from a SeriesLog. Definitions (assembly numbers are the
// records' own, 1-based; "position" is the 0-based order of finishing records):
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
//                            them empty, write_series_outputs() adds them for the plan's
//                            baseline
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
#include <optional>

#include "host_sim/series/learning_axes.hpp"
#include "host_sim/series/series_log.hpp"

namespace mitpar::series {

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

SeriesSummary summarize(const SeriesLog& log, std::uint64_t sim_time_us, double wall_seconds);

}  // namespace mitpar::series

#pragma once
// Everything `run` leaves in DIR except the plots: assemblies.csv, branch_points.csv,
// table.txt (Figure 2.5), summary.json, consoles/<board>.log (what each board printed)
// and, from an engine that models the target's time, timing.json. Existing files are
// overwritten.

#include <filesystem>

#include "host_sim/series/series_log.hpp"
#include "host_sim/series/series_runner.hpp"
#include "host_sim/series/series_summary.hpp"
#include "host_sim/series/summary_json.hpp"

namespace mitpar::series {

// Creates `dir` if needed. Throws std::runtime_error naming a file it cannot write.
SeriesSummary write_series_outputs(const std::filesystem::path& dir, const SeriesLog& log,
                                   const SeriesOutcome& outcome, const SummaryContext& context,
                                   double wall_seconds);

}  // namespace mitpar::series

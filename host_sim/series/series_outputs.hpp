#pragma once
// Everything `run` leaves in DIR except the plots: assemblies.csv, branch_points.csv,
// table.txt (Figure 2.5), summary.json, consoles/<board>.log (what each board printed),
// operator.log (pegs freed by hand; only if there were any) and, from an engine that
// models the target's time, timing.json. Existing files are overwritten. A series run
// from the CLI writes them as it goes (series_files.hpp); these write them whole.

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

// Creates `dir` (and parents) if needed; throws std::runtime_error naming it if it cannot.
void create_output_dir(const std::filesystem::path& dir);

// The files a series's end writes whole: table.txt, summary.json and timing.json (if the
// outcome has it). Throws std::runtime_error naming a file it cannot write.
void write_closing_files(const std::filesystem::path& dir, const SeriesSummary& summary,
                         const SeriesOutcome& outcome, const SummaryContext& context);

}  // namespace mitpar::series

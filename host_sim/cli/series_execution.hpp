#pragma once
// One series from its plan to its folder, as `mitpar-sim run` does it and `mitpar-sim
// sweep` does it for each of its series: the runner, the progress line, the output files
// (host_sim/series/series_outputs.hpp) and the plots.

#include <filesystem>
#include <iosfwd>
#include <string>

#include "host_sim/cli/cell_runner.hpp"
#include "host_sim/series/series_plan.hpp"

namespace mitpar::sim {

struct SeriesStreams {
    std::ostream& out;       // "wrote FILE" lines
    std::ostream& err;       // problems, each line prefixed with `who` and ": "
    std::ostream& progress;  // the assembly progress line (host_sim/series/progress.hpp)
    bool in_place_progress;  // `progress` is a terminal
    std::string who;         // e.g. "mitpar-sim run"
};

struct SeriesResult {
    bool runner_built = false;      // false: no runner was given
    bool series_completed = false;  // every planned assembly finished
    bool files_written = false;     // assemblies.csv, ..., summary.json, consoles, timing.json
    bool plots_written = false;     // the PNGs (or none asked for, or no window to plot)
};

// What a runner factory that makes no runner means (the options tests give none).
inline constexpr const char* kNotBuiltIn =
    "no SeriesRunner for the cell was given; nothing was run";

// True if `factory` makes a runner (it is asked for one, on the native engine).
bool runner_available(const RunnerFactory& factory);

// The series on `engine`. A runner that throws (the cell did not come up: an image the
// emulated engine refused, a board that never booted) is reported as a series that
// stopped at once, with no files.
SeriesResult execute_series(const series::SeriesPlan& plan, const RunnerFactory& factory,
                            const cell::EngineFactory& engine, const std::filesystem::path& out_dir,
                            bool plots, const SeriesStreams& streams);

}  // namespace mitpar::sim

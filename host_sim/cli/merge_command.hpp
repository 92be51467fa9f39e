#pragma once
// `mitpar-sim merge DIR`: a sweep's results from its series folders into DIR: sweep.csv and
// sweep_timing.csv (host_sim/sweep/sweep_csv.hpp), sweep.md (sweep_table.hpp) and the PNGs
// of sweep_plots.hpp. Exit 0 when every folder held a finished series; 1 when some did
// not (they are named; the files are made from the others) or the plots failed; 2 when
// DIR holds no finished series or a file cannot be read or written.

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <string>

namespace mitpar::sim {

void add_merge_command(CLI::App& app, int& exit_code);

int execute_merge(const std::string& dir, bool plots, std::ostream& out, std::ostream& err);

}  // namespace mitpar::sim

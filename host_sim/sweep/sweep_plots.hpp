#pragma once
// The sweep's learning curves through gnuplot (host_sim/series/gnuplot.hpp), from each
// series' assemblies.csv, into the sweep folder:
//   pi1_seeds_<group>.png  PI1 against assembly number, one line per seed, per experiment
//                          and override (<group> as the series folders name it)
//   pi1_bands.png          per experiment and override, the mean PI1 over the seeds at each
//                          assembly number in the band from the lowest to the highest
// with their data files (pi1_seeds_<group>.dat, pi1_bands.dat) and sweep_plots.gnuplot.

#include <filesystem>
#include <vector>

#include "host_sim/sweep/sweep_contents.hpp"

namespace mitpar::sweep {

// Returns the PNGs made; none (and no gnuplot run) if no series has a PI1 window. Throws
// SweepError for an assemblies.csv it cannot read, series::PlotError if gnuplot fails,
// std::runtime_error naming a file it cannot write.
std::vector<std::filesystem::path> write_sweep_plots(const SweepContents& contents,
                                                     const std::filesystem::path& dir);

}  // namespace mitpar::sweep

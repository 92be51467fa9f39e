#pragma once
// Learning-curve plots through gnuplot: a data file and a script in the output directory,
// then `gnuplot SCRIPT`. PNG via pngcairo when this gnuplot has it, else png.
//   pi1.png         PI1 against assembly number (convergence, Figures 4.2/4.3)
//   pi2.png         PI2 against assembly number
//   pi1_vs_pi2.png  PI1 against PI2, every tenth window starred (learning rate, Figure 4.4)
//   learning_axes.png  PI1 and PI2 against assembly number (left) and against the running
//                   total of state visits before the window's first assembly (right, the axis
//                   §4.2 preferred), the baseline's end marked on each
// learning_curve.dat: assembly, PI1, PI2, state visits before that assembly.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "host_sim/series/gnuplot.hpp"
#include "host_sim/series/series_log.hpp"

namespace mitpar::series {

inline constexpr const char* kPlotFiles[] = {"pi1.png", "pi2.png", "pi1_vs_pi2.png",
                                             "learning_axes.png"};

// Writes learning_curve.dat and plots.gnuplot into `dir` and runs gnuplot. Returns the
// PNG files made; none (and no gnuplot run) if no window is complete. `baseline`: the
// leading no-learning assemblies (learning_axes.hpp), marked where it ends (not if 0).
// Throws PlotError if gnuplot is missing or fails.
std::vector<std::filesystem::path> write_plots(const SeriesLog& log,
                                               const std::filesystem::path& dir,
                                               std::uint32_t baseline = 0);

}  // namespace mitpar::series

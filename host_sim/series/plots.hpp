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
#include <iosfwd>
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

// learning_curve.dat a line at a time, for a series written as it runs: the header, then
// each row's line with the state visits before its assembly (false and nothing written if
// the row has no full window).
void write_plot_data_header(std::ostream& out);
bool write_plot_data_line(const AssemblyRow& row, std::uint64_t visits_before_row,
                          std::ostream& out);
// plots.gnuplot and gnuplot over the learning_curve.dat in `dir`, which has `points` data
// lines: write_plots after the data. `visits_at_baseline`: the visits before the first
// learning assembly (baseline + 1).
std::vector<std::filesystem::path> render_plots(const std::filesystem::path& dir,
                                                std::size_t points, std::uint32_t baseline,
                                                std::uint64_t visits_at_baseline);

}  // namespace mitpar::series

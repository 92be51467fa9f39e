#pragma once
// Learning-curve plots through gnuplot: a data file and a script in the output directory,
// then `gnuplot SCRIPT`. PNG via pngcairo when this gnuplot has it, else png.
//   pi1.png         PI1 against assembly number (convergence, Figures 4.2/4.3)
//   pi2.png         PI2 against assembly number
//   pi1_vs_pi2.png  PI1 against PI2, every tenth window starred (learning rate, Figure 4.4)

#include <filesystem>
#include <iosfwd>
#include <vector>

#include "host_sim/series/gnuplot.hpp"
#include "host_sim/series/series_log.hpp"

namespace mitpar::series {

inline constexpr const char* kPlotFiles[] = {"pi1.png", "pi2.png", "pi1_vs_pi2.png"};

// Writes learning_curve.dat and plots.gnuplot into `dir` and runs gnuplot. Returns the
// PNG files made; none (and no gnuplot run) if no window is complete. Throws PlotError if
// gnuplot is missing or fails.
std::vector<std::filesystem::path> write_plots(const SeriesLog& log,
                                               const std::filesystem::path& dir);

// learning_curve.dat a line at a time, for a series written as it runs: the header, then
// each row's line (false and nothing written if the row has no full window).
void write_plot_data_header(std::ostream& out);
bool write_plot_data_line(const AssemblyRow& row, std::ostream& out);
// plots.gnuplot and gnuplot over the learning_curve.dat in `dir`, which has `points`
// lines: write_plots after the data.
std::vector<std::filesystem::path> render_plots(const std::filesystem::path& dir,
                                                std::size_t points);

}  // namespace mitpar::series

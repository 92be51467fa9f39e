#pragma once
// Running gnuplot on a script of ours: the PNG terminal every plot uses, quoting, and the
// errors (gnuplot missing or failing) as PlotError. The series' plots (plots.hpp) and the
// sweep's (host_sim/sweep/sweep_plots.hpp) share it.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace mitpar::series {

class PlotError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// True if a `gnuplot` can be started from PATH.
bool gnuplot_available();

// gnuplot's exit status, or -1 with errno if it could not be started (not on PATH).
int run_gnuplot(const std::vector<std::string>& args);

// A gnuplot single-quoted string.
std::string gnuplot_quoted(const std::string& text);

// Script lines that pick pngcairo when this gnuplot has it, else png, at this size.
std::string png_terminal(int width, int height);

// Runs gnuplot on `script`. Throws PlotError if gnuplot is missing or fails.
void run_gnuplot_script(const std::filesystem::path& script);

}  // namespace mitpar::series

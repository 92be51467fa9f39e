#include "host_sim/series/plots.hpp"

#include <cstdio>
#include <fstream>

#include "host_sim/series/gnuplot.hpp"

namespace mitpar::series {
namespace {

namespace fs = std::filesystem;

constexpr const char* kScript = R"gp(set grid
set key off
set yrange [0:1.05]
set xlabel "assembly number"
set output "pi1.png"
set title "Convergence: PI1 (eq. 4.1) over the next 20 assemblies"
set ylabel "PI1 = necessary X moves / X moves made"
plot "learning_curve.dat" using 1:2 with linespoints pointtype 7 pointsize 0.5
set output "pi2.png"
set title "PI2 (eq. 4.2) over the next 20 assemblies"
set ylabel "PI2 = new states / states visited"
plot "learning_curve.dat" using 1:3 with linespoints pointtype 7 pointsize 0.5
set output "pi1_vs_pi2.png"
set title "Learning rate: PI1 against PI2 (every tenth window starred)"
set xlabel "PI2"
set ylabel "PI1"
set xrange [0:1.05]
plot "learning_curve.dat" using 3:2 with lines, \
     "learning_curve.dat" every 10 using 3:2 with points pointtype 3 pointsize 2
set output
)gp";

}  // namespace

void write_plot_data_header(std::ostream& out) {
    out << "# assembly pi1 pi2 (windows of 20 counted assemblies starting there)\n";
}

bool write_plot_data_line(const AssemblyRow& row, std::ostream& out) {
    if (!row.pi1 || !row.pi2) {
        return false;
    }
    char line[96];
    std::snprintf(line, sizeof(line), "%u %.6f %.6f\n", row.record.number, *row.pi1, *row.pi2);
    out << line;
    return true;
}

std::vector<fs::path> write_plots(const SeriesLog& log, const fs::path& dir) {
    std::ofstream data(dir / "learning_curve.dat", std::ios::trunc);
    write_plot_data_header(data);
    std::size_t points = 0;
    for (const AssemblyRow& row : log.rows()) {
        points += write_plot_data_line(row, data) ? 1 : 0;
    }
    data.close();
    if (!data) {
        throw PlotError((dir / "learning_curve.dat").string() + ": cannot write");
    }
    return render_plots(dir, points);
}

std::vector<fs::path> render_plots(const fs::path& dir, std::size_t points) {
    if (points == 0) {
        return {};
    }
    const fs::path script = dir / "plots.gnuplot";
    {
        std::ofstream out(script, std::ios::trunc);
        out << "cd " << gnuplot_quoted(fs::absolute(dir).string()) << "\n"
            << png_terminal(800, 600) << kScript;
        if (!out) {
            throw PlotError(script.string() + ": cannot write");
        }
    }
    run_gnuplot_script(script);
    std::vector<fs::path> made;
    for (const char* name : kPlotFiles) {
        made.push_back(dir / name);
    }
    return made;
}

}  // namespace mitpar::series

#include "host_sim/series/plots.hpp"

#include <cstdio>
#include <fstream>
#include <string>

#include "host_sim/series/gnuplot.hpp"
#include "host_sim/series/learning_axes.hpp"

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
set autoscale x
)gp";

// learning_axes.png: a 2 x 2 multiplot, the assembly axis beside the visits axis. The
// baseline's end (the first learning assembly, and the visits before it) is a dashed line.
std::string learning_axes_script(std::uint32_t baseline, std::uint64_t visits_at_baseline) {
    std::string s = "set output \"learning_axes.png\"\nset multiplot layout 2,2\n";
    const auto panel = [&](const char* title, const char* xlabel, const char* ylabel,
                           const char* columns, bool visits_axis) {
        s += std::string("set title \"") + title + "\"\nset xlabel \"" + xlabel +
             "\"\nset ylabel \"" + ylabel + "\"\nunset arrow\nunset label\n";
        if (baseline > 0) {
            const std::string x =
                visits_axis ? std::to_string(visits_at_baseline) : std::to_string(baseline + 1);
            s += "set arrow from " + x + ", graph 0 to " + x +
                 ", graph 1 nohead dashtype 2 linewidth 2\n"
                 "set label \"baseline\" at " +
                 x + ", graph 0.95 right offset -0.5,0\n";
        }
        s += std::string("plot \"learning_curve.dat\" using ") + columns +
             " with linespoints pointtype 7 pointsize 0.4\n";
    };
    panel("PI1 (eq. 4.1) by assembly", "assembly number", "PI1", "1:2", false);
    panel("PI1 (eq. 4.1) by state visits (thesis 4.2)", "state visits before the window", "PI1",
          "4:2", true);
    panel("PI2 (eq. 4.2) by assembly", "assembly number", "PI2", "1:3", false);
    panel("PI2 (eq. 4.2) by state visits (thesis 4.2)", "state visits before the window", "PI2",
          "4:3", true);
    s += "unset multiplot\nset output\n";
    return s;
}

}  // namespace

void write_plot_data_header(std::ostream& out) {
    out << "# assembly pi1 pi2 visits_before (windows of 20 counted assemblies starting "
           "there; state visits before that assembly)\n";
}

bool write_plot_data_line(const AssemblyRow& row, std::uint64_t visits_before_row,
                          std::ostream& out) {
    if (!row.pi1 || !row.pi2) {
        return false;
    }
    char line[128];
    std::snprintf(line, sizeof(line), "%u %.6f %.6f %llu\n", row.record.number, *row.pi1, *row.pi2,
                  static_cast<unsigned long long>(visits_before_row));
    out << line;
    return true;
}

std::vector<fs::path> write_plots(const SeriesLog& log, const fs::path& dir,
                                  std::uint32_t baseline) {
    const std::vector<AssemblyRow> rows = log.rows();
    const std::vector<std::uint64_t> before = visits_before(rows);
    std::ofstream data(dir / "learning_curve.dat", std::ios::trunc);
    write_plot_data_header(data);
    std::size_t points = 0;
    std::uint64_t visits_at_baseline = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (rows[i].record.number == baseline + 1) {
            visits_at_baseline = before[i];
        }
        points += write_plot_data_line(rows[i], before[i], data) ? 1 : 0;
    }
    data.close();
    if (!data) {
        throw PlotError((dir / "learning_curve.dat").string() + ": cannot write");
    }
    return render_plots(dir, points, baseline, visits_at_baseline);
}

std::vector<fs::path> render_plots(const fs::path& dir, std::size_t points, std::uint32_t baseline,
                                   std::uint64_t visits_at_baseline) {
    if (points == 0) {
        return {};
    }
    const fs::path script = dir / "plots.gnuplot";
    {
        std::ofstream out(script, std::ios::trunc);
        out << "cd " << gnuplot_quoted(fs::absolute(dir).string()) << "\n"
            << png_terminal(800, 600) << kScript << png_terminal(1200, 900)
            << learning_axes_script(baseline, visits_at_baseline);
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

#include "host_sim/series/plots.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

extern char** environ;

namespace mitpar::series {
namespace {

namespace fs = std::filesystem;

// gnuplot single-quoted string: a quote is written twice.
std::string quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) {
        out += c == '\'' ? "''" : std::string(1, c);
    }
    return out + "'";
}

// Runs gnuplot with the arguments; returns its exit status, or -1 with errno if it could
// not be started.
int run_gnuplot(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    std::string name = "gnuplot";
    argv.push_back(name.data());
    std::vector<std::string> copies = args;
    for (std::string& a : copies) {
        argv.push_back(a.data());
    }
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int err = posix_spawnp(&pid, "gnuplot", nullptr, nullptr, argv.data(), environ);
    if (err != 0) {
        errno = err;
        return -1;
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) {
            return -1;
        }
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

constexpr const char* kScript = R"gp(if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
    set terminal pngcairo size 800,600
} else {
    set terminal png size 800,600
}
set grid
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

bool gnuplot_available() {
    return run_gnuplot({"-e", "exit"}) == 0;
}

std::vector<fs::path> write_plots(const SeriesLog& log, const fs::path& dir) {
    std::ofstream data(dir / "learning_curve.dat", std::ios::trunc);
    data << "# assembly pi1 pi2 (windows of 20 counted assemblies starting there)\n";
    std::size_t points = 0;
    for (const AssemblyRow& row : log.rows()) {
        if (row.pi1 && row.pi2) {
            char line[96];
            std::snprintf(line, sizeof(line), "%u %.6f %.6f\n", row.record.number, *row.pi1,
                          *row.pi2);
            data << line;
            ++points;
        }
    }
    data.close();
    if (!data) {
        throw PlotError((dir / "learning_curve.dat").string() + ": cannot write");
    }
    if (points == 0) {
        return {};
    }
    const fs::path script = dir / "plots.gnuplot";
    {
        std::ofstream out(script, std::ios::trunc);
        out << "cd " << quoted(fs::absolute(dir).string()) << "\n" << kScript;
        if (!out) {
            throw PlotError(script.string() + ": cannot write");
        }
    }
    const int status = run_gnuplot({script.string()});
    if (status < 0) {
        throw PlotError(std::string("cannot run gnuplot (") + std::strerror(errno) +
                        "); install gnuplot-nox, or the CSV files hold the same data");
    }
    if (status != 0) {
        throw PlotError("gnuplot failed on " + script.string() + " (exit " +
                        std::to_string(status) + ")");
    }
    std::vector<fs::path> made;
    for (const char* name : kPlotFiles) {
        made.push_back(dir / name);
    }
    return made;
}

}  // namespace mitpar::series

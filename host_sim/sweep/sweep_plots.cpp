#include "host_sim/sweep/sweep_plots.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "host_sim/series/gnuplot.hpp"
#include "host_sim/series/output_file.hpp"
#include "host_sim/sweep/sweep_error.hpp"

namespace mitpar::sweep {
namespace {

namespace fs = std::filesystem;

using Curve = std::vector<std::pair<std::uint32_t, double>>;  // assembly number, PI1

std::vector<std::string> fields_of(const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream in(line);
    std::string f;
    while (std::getline(in, f, ',')) {
        fields.push_back(f);
    }
    if (!line.empty() && line.back() == ',') {
        fields.emplace_back();
    }
    return fields;
}

// The PI1 windows of one series' assemblies.csv (host_sim/series/csv_writers.hpp).
Curve pi1_curve(const fs::path& csv) {
    std::ifstream in(csv);
    std::string line;
    if (!in || !std::getline(in, line)) {
        throw SweepError(csv.string() + ": cannot read");
    }
    const std::vector<std::string> header = fields_of(line);
    const auto column = [&](const char* name) {
        const auto it = std::find(header.begin(), header.end(), name);
        if (it == header.end()) {
            throw SweepError(csv.string() + ":1: no '" + name + "' column");
        }
        return static_cast<std::size_t>(it - header.begin());
    };
    const std::size_t number = column("number");
    const std::size_t pi1 = column("pi1");
    Curve curve;
    for (std::size_t n = 2; std::getline(in, line); ++n) {
        const std::vector<std::string> f = fields_of(line);
        if (f.size() != header.size()) {
            throw SweepError(csv.string() + ":" + std::to_string(n) + ": " +
                             std::to_string(f.size()) + " fields, the header has " +
                             std::to_string(header.size()));
        }
        if (f[pi1].empty()) {
            continue;
        }
        try {
            curve.emplace_back(static_cast<std::uint32_t>(std::stoul(f[number])),
                               std::stod(f[pi1]));
        } catch (const std::logic_error&) {
            throw SweepError(csv.string() + ":" + std::to_string(n) + ": '" + f[number] + "' or '" +
                             f[pi1] + "' is not a number");
        }
    }
    return curve;
}

std::string data_line(std::uint32_t n, std::initializer_list<double> values) {
    std::string line = std::to_string(n);
    for (double v : values) {
        char text[32];
        std::snprintf(text, sizeof(text), " %.6f", v);
        line += text;
    }
    return line + "\n";
}

struct Group {
    std::string name;
    std::vector<std::pair<std::uint64_t, Curve>> seeds;
};

void write_text(const fs::path& path, const std::string& text) {
    series::write_output_file(path, [&](std::ostream& out) { out << text; });
}

std::string seeds_plot(const Group& g) {
    const std::string data = series::gnuplot_quoted("pi1_seeds_" + g.name + ".dat");
    std::string s = "set output " + series::gnuplot_quoted("pi1_seeds_" + g.name + ".png") +
                    "\nset title " +
                    series::gnuplot_quoted(g.name + ": PI1 (eq. 4.1) of every seed") + "\nplot ";
    for (std::size_t i = 0; i < g.seeds.size(); ++i) {
        s += (i == 0 ? "" : ", \\\n     ") + data + " index " + std::to_string(i) +
             " using 1:2 with lines title " +
             series::gnuplot_quoted("seed " + std::to_string(g.seeds[i].first));
    }
    return s + "\n";
}

std::string bands_data(const Group& g) {
    std::map<std::uint32_t, std::vector<double>> at;
    for (const auto& [seed, curve] : g.seeds) {
        for (const auto& [n, v] : curve) {
            at[n].push_back(v);
        }
    }
    std::string s = "# " + g.name + ": assembly mean min max of PI1 over the seeds\n";
    for (const auto& [n, values] : at) {
        double sum = 0.0;
        for (double v : values) {
            sum += v;
        }
        const auto [low, high] = std::minmax_element(values.begin(), values.end());
        s += data_line(n, {sum / static_cast<double>(values.size()), *low, *high});
    }
    return s;
}

}  // namespace

std::vector<fs::path> write_sweep_plots(const SweepContents& contents, const fs::path& dir) {
    std::vector<Group> groups;
    for (const MergedSeries& s : contents.series) {
        Curve curve = pi1_curve(dir / s.folder / "assemblies.csv");
        if (curve.empty()) {
            continue;
        }
        if (groups.empty() || groups.back().name != s.group) {
            groups.push_back({s.group, {}});
        }
        groups.back().seeds.emplace_back(s.parameters.seed, std::move(curve));
    }
    if (groups.empty()) {
        return {};
    }
    std::vector<fs::path> made;
    std::string script = "cd " + series::gnuplot_quoted(fs::absolute(dir).string()) + "\n" +
                         series::png_terminal(800, 600) +
                         "set termoption noenhanced\nset grid\nset key outside right\n"
                         "set yrange [0:1.05]\nset xlabel \"assembly number\"\n"
                         "set ylabel \"PI1 over the next 20 counted assemblies\"\n";
    std::string bands;
    for (std::size_t i = 0; i < groups.size(); ++i) {
        const Group& g = groups[i];
        std::string seeds;
        for (const auto& [seed, curve] : g.seeds) {
            seeds += "# seed " + std::to_string(seed) + ": assembly PI1\n";
            for (const auto& [n, v] : curve) {
                seeds += data_line(n, {v});
            }
            seeds += "\n\n";
        }
        write_text(dir / ("pi1_seeds_" + g.name + ".dat"), seeds);
        script += seeds_plot(g);
        made.push_back(dir / ("pi1_seeds_" + g.name + ".png"));
        bands += bands_data(g) + "\n\n";
    }
    write_text(dir / "pi1_bands.dat", bands);
    const int columns = static_cast<int>(std::min<std::size_t>(3, groups.size()));
    const int rows = static_cast<int>((groups.size() + 2) / 3);
    script += series::png_terminal(480 * columns, 360 * rows) +
              "set termoption noenhanced\nset key inside bottom right\n"
              "set output \"pi1_bands.png\"\nset multiplot layout " +
              std::to_string(rows) + "," + std::to_string(columns) +
              " title \"PI1 over the seeds: mean, and the range from lowest to highest\"\n";
    for (std::size_t i = 0; i < groups.size(); ++i) {
        const std::string index = " index " + std::to_string(i);
        script += "set title " + series::gnuplot_quoted(groups[i].name) +
                  "\nplot \"pi1_bands.dat\"" + index +
                  " using 1:3:4 with filledcurves fillcolor rgb \"#b0c4de\" title \"range\", \\\n"
                  "     \"pi1_bands.dat\"" +
                  index +
                  " using 1:2 with lines linewidth 2 linecolor rgb \"#1f3b73\" title "
                  "\"mean\"\n";
    }
    script += "unset multiplot\nset output\n";
    made.push_back(dir / "pi1_bands.png");
    const fs::path script_path = dir / "sweep_plots.gnuplot";
    write_text(script_path, script);
    series::run_gnuplot_script(script_path);
    return made;
}

}  // namespace mitpar::sweep

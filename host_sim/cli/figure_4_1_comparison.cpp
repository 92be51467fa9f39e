#include "host_sim/cli/figure_4_1_comparison.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "host_sim/cli/figure_4_1.hpp"

namespace mitpar::sim {
namespace {

constexpr std::size_t kQuantities = 4;
constexpr const char* kNames[kQuantities] = {"Fx", "Ft", "DFx/DZ", "DFt/DZ"};
constexpr std::size_t kFigureColumn[kQuantities] = {0, 2, 3, 5};  // in a Figure41Row
constexpr std::size_t kDfx = 2;
constexpr std::size_t kDft = 3;
using Quantities = std::array<std::vector<double>, kQuantities>;

std::string cell_text(const MeanSd& s) {
    char text[40];
    std::snprintf(text, sizeof(text), "%9.3f +- %6.3f", s.mean, s.sd);
    return text;
}

void print_row(const char* label, const char* angle, std::size_t n, const Quantities& q,
               std::ostream& out) {
    char head[40];
    std::snprintf(head, sizeof(head), "%-11s %5s %3zu", label, angle, n);
    out << head;
    for (const std::vector<double>& v : q) {
        out << "  " << cell_text(mean_sd(v));
    }
    out << "\n";
}

std::optional<double> mean_of(const std::map<double, Quantities>& at, double deg, std::size_t i) {
    for (const auto& [d, q] : at) {
        if (std::fabs(d - deg) < 1e-6 && !q[i].empty()) {
            return mean_sd(q[i]).mean;
        }
    }
    return std::nullopt;
}

}  // namespace

MeanSd mean_sd(const std::vector<double>& v) {
    MeanSd s;
    for (double x : v) {
        s.mean += x / static_cast<double>(v.size());
    }
    for (double x : v) {
        s.sd += (x - s.mean) * (x - s.mean) / static_cast<double>(v.size());
    }
    s.sd = std::sqrt(s.sd);
    return s;
}

void print_figure_4_1_comparison(const cell::ProbeResult& result, std::ostream& out) {
    std::map<double, Quantities> at;
    for (const cell::ProbeSample& s : result.results) {
        Quantities& q = at[s.angle_deg];
        if (s.reached_limit()) {
            const double v[kQuantities] = {s.fx, s.ft, s.dfx, s.dft};
            for (std::size_t i = 0; i < kQuantities; ++i) {
                q[i].push_back(v[i]);
            }
        }
    }
    out << "Per tilt, mean +- sd of the approaches that reached the limit, beside Figure 4.1 "
           "where it gives the tilt:\n";
    char head[40];
    std::snprintf(head, sizeof(head), "%-11s %5s %3s", "", "deg", "n");
    out << head;
    for (const char* name : kNames) {
        char column[40];
        std::snprintf(column, sizeof(column), "  %18s", name);
        out << column;
    }
    out << "\n";
    std::map<double, Quantities> thesis;
    for (const auto& [deg, q] : at) {
        char angle[16];
        std::snprintf(angle, sizeof(angle), "%.1f", deg);
        if (q[0].empty()) {
            char line[80];
            std::snprintf(line, sizeof(line), "%-11s %5s %3d  (no approach reached the limit)\n",
                          "cell", angle, 0);
            out << line;
        } else {
            print_row("cell", angle, q[0].size(), q, out);
        }
        const auto rows = figure_4_1(deg);
        if (rows.empty()) {
            continue;
        }
        Quantities fig;
        for (const Figure41Row& row : rows) {
            for (std::size_t i = 0; i < kQuantities; ++i) {
                fig[i].push_back(row[kFigureColumn[i]]);
            }
        }
        print_row("Figure 4.1", angle, rows.size(), fig, out);
        thesis[deg] = fig;
    }
    for (const std::size_t i : {kDfx, kDft}) {
        const auto high = mean_of(at, 1.5, i);
        const auto low = mean_of(at, 1.0, i);
        if (!high || !low || *low == 0.0) {
            continue;
        }
        char line[160];
        std::snprintf(line, sizeof(line), "%s at 1.5 deg over 1.0 deg: %.3f (Figure 4.1: %.3f)\n",
                      kNames[i], *high / *low, *mean_of(thesis, 1.5, i) / *mean_of(thesis, 1.0, i));
        out << line;
    }
}

}  // namespace mitpar::sim

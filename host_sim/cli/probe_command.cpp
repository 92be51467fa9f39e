#include "host_sim/cli/probe_command.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "firmware/learner/names.hpp"
#include "host_sim/cell/cell.hpp"
#include "host_sim/cli/engine_choice.hpp"
#include "host_sim/cli/figure_4_1.hpp"
#include "host_sim/cli/figure_4_1_comparison.hpp"
#include "host_sim/cli/plant_choice.hpp"

namespace mitpar::sim {

using cell::ProbeOptions;
using cell::ProbeResult;
using cell::ProbeSample;

namespace {

struct Stats {
    double mean = 0.0;
    double sd = 0.0;
    double lo = 1e300;
    double hi = -1e300;
};

Stats stats_of(const std::vector<double>& v) {
    Stats s;
    for (double x : v) {
        s.mean += x / static_cast<double>(v.size());
        s.lo = std::min(s.lo, x);
        s.hi = std::max(s.hi, x);
    }
    for (double x : v) {
        s.sd += (x - s.mean) * (x - s.mean) / static_cast<double>(v.size());
    }
    s.sd = std::sqrt(s.sd);
    return s;
}

constexpr std::size_t kColumns = 6;
constexpr const char* kNames[kColumns] = {"Fx", "Fz", "Ft", "DFx/DZ", "DFz/DZ", "DFt/DZ"};
using Columns = std::array<std::vector<double>, kColumns>;

std::array<double, kColumns> values(const ProbeSample& s) {
    return {s.fx, s.fz, s.ft, s.dfx, s.dfz, s.dft};
}

// The mean and sd rows of `cols`, labelled `what` ("mean" / "sd" after it).
void print_stats(const Columns& cols, const std::string& what, std::ostream& out) {
    for (const bool mean : {true, false}) {
        for (const std::vector<double>& col : cols) {
            const Stats st = stats_of(col);
            out << std::setw(12) << std::setprecision(6) << (mean ? st.mean : st.sd);
        }
        out << "  " << what << (mean ? "mean" : "sd") << "\n";
    }
}

std::string annotation(const ProbeSample& s) {
    if (s.reached_limit()) {
        return "";
    }
    std::string text = std::string(" (") + firmware::learner::to_string(s.outcome);
    if (s.reason != protocol::AssemblyReason::kNone) {
        text += std::string(": ") + firmware::learner::to_string(s.reason);
    }
    return text + ")";
}

}  // namespace

void print_probe_table(const ProbeResult& result, const ProbeOptions& o, std::ostream& out) {
    std::map<double, std::vector<const ProbeSample*>> by_angle;
    for (const ProbeSample& s : result.results) {
        by_angle[s.angle_deg].push_back(&s);
    }
    out << std::fixed;
    // Largest repeat spread (per quantity, over angles) and the overall span, of the
    // approaches that reached the limit.
    std::array<double, kColumns> worst_sd{};
    std::array<double, kColumns> lo;
    std::array<double, kColumns> hi;
    lo.fill(1e300);
    hi.fill(-1e300);
    for (const auto& [deg, samples] : by_angle) {
        out << "State values for contact at " << std::setprecision(1) << deg
            << " degrees (increment " << std::setprecision(3) << o.increment << " in, force limit "
            << o.force_limit << ")\n";
        for (const char* n : kNames) {
            out << std::setw(12) << n;
        }
        out << "  mode\n";
        Columns cols;
        for (const ProbeSample* s : samples) {
            const auto v = values(*s);
            for (std::size_t i = 0; i < kColumns; ++i) {
                out << std::setw(12) << std::setprecision(6) << v[i];
                if (s->reached_limit()) {
                    cols[i].push_back(v[i]);
                }
            }
            out << "  " << plant::to_string(s->mode) << annotation(*s) << "\n";
        }
        if (!cols[0].empty()) {
            print_stats(cols, "", out);
            for (std::size_t i = 0; i < kColumns; ++i) {
                const Stats st = stats_of(cols[i]);
                worst_sd[i] = std::max(worst_sd[i], st.sd);
                lo[i] = std::min(lo[i], st.lo);
                hi[i] = std::max(hi[i], st.hi);
            }
        }
        const auto thesis = figure_4_1(deg);
        if (!thesis.empty()) {
            Columns fig;
            for (const Figure41Row& row : thesis) {
                for (std::size_t i = 0; i < kColumns; ++i) {
                    fig[i].push_back(row[i]);
                }
            }
            print_stats(fig, "Figure 4.1 ", out);
        }
        out << "\n";
    }
    // A state must be wider than the repeat scatter (±2 sd) to be reproducible; that bounds
    // the discretisation level from above (§4.1, §4.6: "around 5 to 10").
    out << "Suggested state ranges for discretisation (bin >= 4 x worst repeat sd):\n";
    for (std::size_t i = 0; i < kColumns; ++i) {
        const double bin = std::max(4.0 * worst_sd[i], 1e-9);
        const double span = hi[i] - lo[i];
        const int levels = std::clamp(static_cast<int>(std::floor(span / bin)), 2, 10);
        out << std::setw(8) << kNames[i] << ": range [" << std::setprecision(4) << lo[i] << ", "
            << hi[i] << "], worst sd " << worst_sd[i] << ", min bin " << bin << ", levels "
            << levels << "\n";
    }
    out << "\n";
    print_figure_4_1_comparison(result, out);
}

void print_probe_csv_header(std::ostream& out) {
    out << "kind,angle_deg,repeat,z,fx,fz,ft,dfx_dz,dfz_dz,dft_dz,mode,limit,step,outcome\n";
}

void print_probe_csv_row(const char* kind, const ProbeSample& s, std::ostream& out) {
    out << kind << "," << s.angle_deg << "," << s.repeat << "," << s.z << "," << s.fx << "," << s.fz
        << "," << s.ft << "," << s.dfx << "," << s.dfz << "," << s.dft << ","
        << plant::to_string(s.mode) << "," << (s.reached_limit() ? 1 : 0) << "," << s.step << ","
        << firmware::learner::to_string(s.outcome) << "\n";
}

void print_trace_line(const ProbeSample& s, std::ostream& out) {
    out << std::fixed << std::setprecision(1) << "angle " << s.angle_deg << " rep " << s.repeat
        << " step " << s.step << std::setprecision(4) << "  Z " << std::setw(8) << s.z << "  Fx "
        << std::setw(8) << s.fx << "  Fz " << std::setw(8) << s.fz << "  Ft " << std::setw(8)
        << s.ft << "  " << plant::to_string(s.mode) << annotation(s) << "\n";
}

void add_probe_command(CLI::App& app, PlantChoice& plant_choice, int& status) {
    auto* cmd = app.add_subcommand(
        "probe",
        "State-resolution test of thesis §4.1 (Figure 4.1) on the simulated cell: the learner's "
        "`probe` through the servo and force_io, forces and derivatives at the force limit for "
        "hole tilts from 1 to 5 degrees");
    auto options = std::make_shared<ProbeOptions>();
    auto csv = std::make_shared<bool>(false);
    auto trace = std::make_shared<bool>(false);
    auto engine = std::make_shared<EngineChoice>();
    add_engine_options(*cmd, *engine);
    cmd->add_option("--from", options->angle_from_deg, "First hole tilt, degrees")
        ->capture_default_str();
    cmd->add_option("--to", options->angle_to_deg, "Last hole tilt, degrees")
        ->capture_default_str();
    cmd->add_option("--step", options->angle_step_deg, "Tilt step, degrees")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--repeats", options->repeats, "Approaches per angle")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--increment", options->increment, "Move along the NAP, in (increment_z)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--force-limit", options->force_limit, "Eq. 2.1 limit, lb (force_limit)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--z-error", options->z_error,
                    "Random start Z error per approach, in (uniform +-)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_flag("--csv", *csv, "Machine-readable output");
    cmd->add_flag("--trace", *trace,
                  "Print every NAP step the learner reports (Z, forces, the plant's contact)");
    cmd->callback([options, csv, trace, engine, &plant_choice, &status] {
        ProbeOptions o = *options;
        o.seed = plant_choice.seed;
        try {
            o.engine = engine_factory(*engine);
        } catch (const std::invalid_argument& e) {
            std::cerr << "mitpar-sim probe: " << e.what() << "\n";
            status = 2;
            return;
        }
        const plant::PlantConfig config = plant_choice.load();
        if (*csv) {
            print_probe_csv_header(std::cout);
        }
        cell::ProbeTrace tracer = nullptr;
        if (*trace) {
            tracer = [csv](const ProbeSample& s) {
                if (*csv) {
                    print_probe_csv_row(
                        s.outcome == protocol::ProbeOutcome::kStep ? "step" : "last", s, std::cout);
                } else {
                    print_trace_line(s, std::cout);
                }
            };
        }
        ProbeResult r;
        try {
            r = cell::run_cell_probe(config, o, tracer);
        } catch (const std::exception& e) {  // CellError; an image the emulated engine refused
            std::cerr << "mitpar-sim probe: " << e.what() << "\n";
            status = 1;
            return;
        }
        if (*csv) {
            for (const ProbeSample& s : r.results) {
                print_probe_csv_row("result", s, std::cout);
            }
        } else {
            std::cout << "plant " << config.name << ", seed " << o.seed << ", cell "
                      << std::setprecision(1) << std::fixed << r.sim_seconds << " s simulated\n\n";
            print_probe_table(r, o, std::cout);
        }
    });
}

}  // namespace mitpar::sim

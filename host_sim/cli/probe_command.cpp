#include "host_sim/cli/probe_command.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>

#include "host_sim/cli/plant_choice.hpp"

namespace mitpar::sim {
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

constexpr const char* kNames[6] = {"Fx", "Fz", "Ft", "DFx/DZ", "DFz/DZ", "DFt/DZ"};

std::array<double, 6> values(const ProbeSample& s) {
    return {s.fx, s.fz, s.ft, s.dfx, s.dfz, s.dft};
}

}  // namespace

void print_probe_table(const ProbeResult& result, const ProbeOptions& o, std::ostream& out) {
    std::map<double, std::vector<const ProbeSample*>> by_angle;
    for (const ProbeSample& s : result.results) {
        by_angle[s.angle_deg].push_back(&s);
    }
    out << std::fixed;
    // Largest repeat spread (per quantity, over angles) and the overall span.
    std::array<double, 6> worst_sd{};
    std::array<double, 6> lo;
    std::array<double, 6> hi;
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
        std::array<std::vector<double>, 6> cols;
        for (const ProbeSample* s : samples) {
            const auto v = values(*s);
            for (int i = 0; i < 6; ++i) {
                out << std::setw(12) << std::setprecision(6) << v[i];
                cols[i].push_back(v[i]);
            }
            out << "  " << plant::to_string(s->mode) << (s->reached_limit ? "" : " (no limit)")
                << "\n";
        }
        for (const char* label : {"mean", "sd"}) {
            for (int i = 0; i < 6; ++i) {
                const Stats st = stats_of(cols[i]);
                out << std::setw(12) << std::setprecision(6) << (label[0] == 'm' ? st.mean : st.sd);
                if (label[0] == 's') {
                    worst_sd[i] = std::max(worst_sd[i], st.sd);
                    lo[i] = std::min(lo[i], st.lo);
                    hi[i] = std::max(hi[i], st.hi);
                }
            }
            out << "  " << label << "\n";
        }
        out << "\n";
    }
    // A state must be wider than the repeat scatter (±2 sd) to be reproducible; that bounds
    // the discretisation level from above (§4.1, §4.6: "around 5 to 10").
    out << "Suggested state ranges for discretisation (bin >= 4 x worst repeat sd):\n";
    for (int i = 0; i < 6; ++i) {
        const double bin = std::max(4.0 * worst_sd[i], 1e-9);
        const double span = hi[i] - lo[i];
        const int levels = std::clamp(static_cast<int>(std::floor(span / bin)), 2, 10);
        out << std::setw(8) << kNames[i] << ": range [" << std::setprecision(4) << lo[i] << ", "
            << hi[i] << "], worst sd " << worst_sd[i] << ", min bin " << bin << ", levels "
            << levels << "\n";
    }
}

void print_probe_csv_header(std::ostream& out) {
    out << "kind,angle_deg,repeat,z,fx,fz,ft,dfx_dz,dfz_dz,dft_dz,mode,limit\n";
}

void print_probe_csv_row(const char* kind, const ProbeSample& s, std::ostream& out) {
    out << kind << "," << s.angle_deg << "," << s.repeat << "," << s.z << "," << s.fx << "," << s.fz
        << "," << s.ft << "," << s.dfx << "," << s.dfz << "," << s.dft << ","
        << plant::to_string(s.mode) << "," << (s.reached_limit ? 1 : 0) << "\n";
}

void print_trace_line(const ProbeSample& s, std::ostream& out) {
    out << std::fixed << std::setprecision(1) << "angle " << s.angle_deg << " rep " << s.repeat
        << std::setprecision(4) << "  Z " << std::setw(8) << s.z << "  Fx " << std::setw(8) << s.fx
        << "  Fz " << std::setw(8) << s.fz << "  Ft " << std::setw(8) << s.ft << "  "
        << plant::to_string(s.mode) << "\n";
}

void add_probe_command(CLI::App& app, PlantChoice& plant_choice) {
    auto* cmd = app.add_subcommand(
        "probe",
        "State-resolution test of thesis §4.1 (Figure 4.1): forces and derivatives "
        "at the force limit for hole tilts from 1 to 5 degrees");
    auto options = std::make_shared<ProbeOptions>();
    auto csv = std::make_shared<bool>(false);
    auto trace = std::make_shared<bool>(false);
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
    cmd->add_option("--increment", options->increment, "Move along the NAP, in")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--force-limit", options->force_limit, "Eq. 2.1 limit, lb")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_flag("--csv", *csv, "Machine-readable output");
    cmd->add_flag("--trace", *trace, "Print every step (Z, forces, contact mode)");
    cmd->callback([options, csv, trace, &plant_choice] {
        ProbeOptions o = *options;
        o.seed = plant_choice.seed;
        const plant::PlantConfig config = plant_choice.load();
        if (*csv) {
            print_probe_csv_header(std::cout);
        }
        ProbeTrace tracer = nullptr;
        if (*trace) {
            tracer = [csv](const ProbeSample& s) {
                if (*csv) {
                    print_probe_csv_row("step", s, std::cout);
                } else {
                    print_trace_line(s, std::cout);
                }
            };
        }
        const ProbeResult r = run_probe(config, o, tracer);
        if (*csv) {
            for (const ProbeSample& s : r.results) {
                print_probe_csv_row("result", s, std::cout);
            }
        } else {
            std::cout << "plant " << config.name << ", seed " << o.seed << "\n\n";
            print_probe_table(r, o, std::cout);
        }
    });
}

}  // namespace mitpar::sim

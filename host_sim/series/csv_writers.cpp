#include "host_sim/series/csv_writers.hpp"

#include <cstdio>
#include <ostream>
#include <string>

#include "firmware/learner/names.hpp"

namespace mitpar::series {
namespace {

namespace fl = mitpar::firmware::learner;

std::string fixed6(double v) {
    char text[48];
    std::snprintf(text, sizeof(text), "%.6f", v);
    return text;
}

std::string optional6(const std::optional<double>& v) {
    return v ? fixed6(*v) : std::string();
}

}  // namespace

void write_assemblies_header(std::ostream& out) {
    out << "number,outcome,reason,necessary_x_moves,total_x_moves,new_states,states_visited,"
           "branch_points,sim_seconds,pi1,pi2\n";
}

void write_assembly_line(const AssemblyRow& row, std::ostream& out) {
    const protocol::AssemblyRecord& r = row.record;
    out << r.number << ',' << fl::to_string(r.outcome) << ',' << fl::to_string(r.reason) << ','
        << r.necessary_x_moves << ',' << r.total_x_moves << ',' << r.new_states << ','
        << r.states_visited << ',' << r.branch_points << ','
        << fixed6(static_cast<double>(row.sim_duration_us) / 1e6) << ',' << optional6(row.pi1)
        << ',' << optional6(row.pi2) << '\n';
}

void write_branch_points_header(std::ostream& out) {
    out << "assembly,outcome,branch,states,net_x,net_theta\n";
}

void write_branch_point_line(const protocol::BranchPointRecord& b,
                             std::optional<protocol::AssemblyOutcome> outcome, std::ostream& out) {
    out << b.assembly << ',' << (outcome ? fl::to_string(*outcome) : "unknown") << ','
        << b.index + 1 << ',';
    for (std::uint32_t i = 0; i < b.key_count && i < protocol::kBranchKeySlots; ++i) {
        out << (i == 0 ? "" : " ") << b.key[i];
    }
    out << ',' << b.net_x << ',' << b.net_theta << '\n';
}

void write_assemblies_csv(const SeriesLog& log, std::ostream& out) {
    write_assemblies_header(out);
    for (const AssemblyRow& row : log.rows()) {
        write_assembly_line(row, out);
    }
}

void write_branch_points_csv(const SeriesLog& log, std::ostream& out) {
    write_branch_points_header(out);
    for (const protocol::BranchPointRecord& b : log.branch_points()) {
        write_branch_point_line(b, log.outcome_of(b.assembly), out);
    }
}

}  // namespace mitpar::series

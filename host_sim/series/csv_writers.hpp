#pragma once
// assemblies.csv and branch_points.csv. Fixed formats (header first, '\n' line ends,
// 6 decimals for PI and seconds, an empty field for a missing window) so that the same
// log gives the same bytes.
//
//   assemblies.csv     number,outcome,reason,necessary_x_moves,total_x_moves,new_states,
//                      states_visited,branch_points,sim_seconds,pi1,pi2
//   branch_points.csv  assembly,outcome,branch,states,net_x,net_theta
//                      (branch 1-based; states: the key's indices separated by spaces;
//                      net_x/net_theta: signed increments left in place at the branch point)

#include <iosfwd>
#include <optional>

#include "host_sim/series/series_log.hpp"

namespace mitpar::series {

// Whole files from a log that kept everything.
void write_assemblies_csv(const SeriesLog& log, std::ostream& out);
void write_branch_points_csv(const SeriesLog& log, std::ostream& out);

// The same files a line at a time: the header, then one line per row or point.
void write_assemblies_header(std::ostream& out);
void write_assembly_line(const AssemblyRow& row, std::ostream& out);
void write_branch_points_header(std::ostream& out);
void write_branch_point_line(const protocol::BranchPointRecord& point,
                             std::optional<protocol::AssemblyOutcome> outcome, std::ostream& out);

}  // namespace mitpar::series

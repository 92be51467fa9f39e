#pragma once
// sweep.md: the sweep's results as a Markdown table, one row per experiment and override
// (read_sweep's order), over the seeds of each: how many series ran to their end, and the
// mean with the range in brackets of the README's results fields,
//   success after 50                summary.json success_rate_after_50
//   PI1 after 50                    pi1_after_50
//   distinct states                 distinct_states
//   median branch points, last 50   median_branch_points_last_50
// beside what the thesis reports for the experiment (Experiment::thesis_result). A field
// that some series left null is averaged over the others and says over how many. One line
// above the table says what was swept.

#include <iosfwd>

#include "host_sim/sweep/sweep_contents.hpp"

namespace mitpar::sweep {

void write_sweep_table(const SweepContents& contents, std::ostream& out);

}  // namespace mitpar::sweep

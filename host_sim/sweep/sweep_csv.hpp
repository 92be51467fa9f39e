#pragma once
// sweep.csv: one row per finished series of a sweep, in read_sweep's order:
//
//   series,experiment,override,seed,planned_assemblies,<summary.json's fields>
//
// `override` is the series' overrides as "KEY=VALUE" separated by spaces (empty for none).
// The summary fields are every field of summary.json but its `experiment` and `seed` (the
// parameters say them) and `wall_seconds` and `speedup`, the two that differ between two
// runs of the same series: those go to sweep_timing.csv (series,wall_seconds,speedup), so
// that sweep.csv is the same bytes however the sweep was run (alone, --jobs, sharded).
// Fields are quoted (RFC 4180) only where they hold a comma, a quote or a line end.

#include <iosfwd>

#include "host_sim/sweep/sweep_contents.hpp"

namespace mitpar::sweep {

void write_sweep_csv(const SweepContents& contents, std::ostream& out);
void write_sweep_timing_csv(const SweepContents& contents, std::ostream& out);

}  // namespace mitpar::sweep

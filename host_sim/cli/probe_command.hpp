#pragma once
// `mitpar-sim probe`: the §4.1 state-resolution test on the simulated cell, through the
// firmware images (host_sim/cell/cell_probe.hpp). One file per subcommand; each adds itself
// to the app and runs when selected.

#include <CLI/CLI.hpp>
#include <iosfwd>

#include "host_sim/cell/cell_probe.hpp"

namespace mitpar::sim {

struct PlantChoice;  // plant_choice.hpp

// `status` becomes 1 if the cell fails under the probe (the error goes to stderr).
void add_probe_command(CLI::App& app, PlantChoice& plant, int& status);

// Output, separate from parsing so the tests can check it.
void print_probe_table(const cell::ProbeResult& result, const cell::ProbeOptions& options,
                       std::ostream& out);
void print_probe_csv_header(std::ostream& out);
void print_probe_csv_row(const char* kind, const cell::ProbeSample& s, std::ostream& out);
void print_trace_line(const cell::ProbeSample& s, std::ostream& out);

}  // namespace mitpar::sim

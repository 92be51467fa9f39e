#pragma once
// `mitpar-sim probe`: the §4.1 state-resolution test. One file per subcommand; each adds
// itself to the app and runs when selected.

#include <CLI/CLI.hpp>
#include <iosfwd>

#include "host_sim/cli/probe.hpp"

namespace mitpar::sim {

struct PlantChoice;  // plant_choice.hpp

void add_probe_command(CLI::App& app, PlantChoice& plant);

// Output, separate from parsing so the tests can check it.
void print_probe_table(const ProbeResult& result, const ProbeOptions& options, std::ostream& out);
void print_probe_csv_header(std::ostream& out);
void print_probe_csv_row(const char* kind, const ProbeSample& s, std::ostream& out);
void print_trace_line(const ProbeSample& s, std::ostream& out);

}  // namespace mitpar::sim

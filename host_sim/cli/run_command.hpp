#pragma once
// `mitpar-sim run`: a series of assemblies on the simulated cell, into --out DIR
// (assemblies.csv, branch_points.csv, table.txt, summary.json, PNG learning curves, the
// boards' consoles, and timing.json from the emulated engine).
// Exit 0 when the series completed and every file was written; 1 when the runner stopped
// early or the plots failed (the other files are still written); 2 for bad options or
// configs, and without a runner.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

#include "host_sim/cli/cell_runner.hpp"
#include "host_sim/cli/engine_choice.hpp"

namespace mitpar::sim {

struct RunOptions {
    std::string experiment;
    std::string config_file;
    std::optional<std::uint32_t> assemblies;
    std::optional<std::uint64_t> seed;
    std::optional<std::uint32_t> baseline;
    std::string out = "results";
    bool plots = true;
    EngineChoice engine;
};

// `exit_code` is set when the subcommand runs.
void add_run_command(CLI::App& app, RunnerFactory factory, int& exit_code);

// The work, separate from parsing so the tests can run it. `in_place_progress`: stderr is
// a terminal.
int execute_run(const RunOptions& options, const RunnerFactory& factory, std::ostream& out,
                std::ostream& err, bool in_place_progress);

}  // namespace mitpar::sim

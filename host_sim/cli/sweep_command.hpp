#pragma once
// `mitpar-sim sweep`: a grid of series (experiments x seeds x varied run-config keys,
// host_sim/sweep/sweep_spec.hpp) into one folder each under --out, with `run`'s files;
// --shard K/N (or a Slurm array task's environment) runs its share, --jobs J that many
// series at once, and a series already complete in its folder is skipped
// (host_sim/sweep/sweep_run.hpp). Exit 0 when every series of the shard has its files
// (a series the cell stopped early included: its summary says so), 1 when some failed,
// 2 for bad options, sweep files or folders.

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <string>

#include "host_sim/cli/cell_runner.hpp"
#include "host_sim/cli/engine_choice.hpp"
#include "host_sim/sweep/shard.hpp"
#include "host_sim/sweep/sweep_spec.hpp"

namespace mitpar::sim {

struct SweepOptions {
    std::string config_file;
    sweep::SweepFlags flags;
    std::string out;
    std::string shard;  // "K/N"; empty: the Slurm array task's, else 1/1
    unsigned jobs = 1;
    bool plots = true;
    EngineChoice engine;
};

void add_sweep_command(CLI::App& app, RunnerFactory factory, int& exit_code);

int execute_sweep(const SweepOptions& options, const RunnerFactory& factory,
                  const sweep::Environment& getenv, std::ostream& progress, std::ostream& err);

}  // namespace mitpar::sim

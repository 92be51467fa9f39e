#include "host_sim/cli/sweep_command.hpp"

#include <cstdlib>
#include <iostream>

#include "host_sim/cli/series_execution.hpp"
#include "host_sim/series/run_config.hpp"
#include "host_sim/sweep/sweep_grid.hpp"
#include "host_sim/sweep/sweep_run.hpp"

namespace mitpar::sim {
namespace {

// Where a series' "wrote FILE" lines and assembly progress go in a sweep: nowhere (the
// sweep's progress says which series are done).
class Discard : public std::streambuf {
  protected:
    int overflow(int c) override { return traits_type::not_eof(c); }
};

}  // namespace

int execute_sweep(const SweepOptions& o, const RunnerFactory& factory,
                  const sweep::Environment& getenv, std::ostream& progress, std::ostream& err) {
    std::vector<sweep::SweepPoint> grid;
    sweep::SweepRunOptions run;
    try {
        const std::optional<sweep::SweepFile> file =
            o.config_file.empty() ? std::nullopt
                                  : std::optional(sweep::read_sweep_file(o.config_file));
        grid = sweep::expand_grid(sweep::make_sweep_spec(file, o.flags));
        const std::optional<sweep::Shard> from_slurm =
            o.shard.empty() ? sweep::shard_from_environment(getenv) : std::nullopt;
        run.shard =
            o.shard.empty() ? from_slurm.value_or(sweep::Shard{}) : sweep::parse_shard(o.shard);
    } catch (const std::exception& e) {  // SweepError, ConfigError
        err << "mitpar-sim sweep: " << e.what() << "\n";
        return 2;
    }
    cell::EngineFactory engine;
    try {
        engine = engine_factory(o.engine);
    } catch (const std::invalid_argument& e) {
        err << "mitpar-sim sweep: " << e.what() << "\n";
        return 2;
    }
    if (!runner_available(factory)) {
        err << "mitpar-sim sweep: " << kNotBuiltIn << "\n";
        return 2;
    }
    run.out = o.out;
    run.jobs = o.jobs;
    const auto series = [&](const sweep::SweepPoint& point, const std::filesystem::path& folder) {
        Discard discard;
        std::ostream quiet(&discard);
        const SeriesResult r =
            execute_series(point.plan, factory, engine, folder, o.plots,
                           {quiet, err, quiet, false, "mitpar-sim sweep: " + point.folder});
        return r.files_written && r.plots_written;
    };
    try {
        const sweep::SweepTally tally = sweep::run_sweep(grid, run, series, progress);
        return tally.failed == 0 ? 0 : 1;
    } catch (const std::exception& e) {  // SweepError, system_error (fork)
        err << "mitpar-sim sweep: " << e.what() << "\n";
        return 2;
    }
}

void add_sweep_command(CLI::App& app, RunnerFactory factory, int& exit_code) {
    auto* cmd = app.add_subcommand(
        "sweep",
        "Run a grid of series (experiments x seeds x varied config keys), one folder "
        "each; shardable (--shard K/N, Slurm arrays), resumable");
    auto o = std::make_shared<SweepOptions>();
    cmd->add_option("--config", o->config_file,
                    "TOML sweep file: experiments, seeds, [vary] KEY = [values], and run-config "
                    "keys for every series")
        ->check(CLI::ExistingFile);
    cmd->add_option("--experiments", o->flags.experiments,
                    "Experiments, comma-separated (default: the file's, else every one)");
    cmd->add_option("--seeds", o->flags.seeds, "Seeds, such as 1-10 or 1,4,7-9");
    cmd->add_option("--assemblies", o->flags.assemblies, "Assemblies in each series (default 150)")
        ->check(CLI::Range(1u, series::kMaxAssemblies));
    cmd->add_option("--baseline", o->flags.baseline,
                    "Leading no-learning assemblies (default: each experiment's)")
        ->check(CLI::Range(0u, series::kMaxAssemblies));
    cmd->add_option("--vary", o->flags.vary,
                    "KEY=V1,V2,...: a run-config key's values (repeat for more keys)");
    cmd->add_option("--out", o->out, "Sweep folder: one folder per series in it")->required();
    cmd->add_option("--shard", o->shard,
                    "K/N: run shard K of N (default: a Slurm array task's, else all)");
    cmd->add_option("--jobs", o->jobs, "Series at once, each in its own process")
        ->capture_default_str()
        ->check(CLI::Range(1u, 256u));
    cmd->add_flag("!--no-plots", o->plots, "Skip each series' gnuplot PNGs");
    add_engine_options(*cmd, o->engine);
    cmd->callback([o, factory, &exit_code] {
        exit_code = execute_sweep(
            *o, factory, [](const char* name) { return std::getenv(name); }, std::cerr, std::cerr);
    });
}

}  // namespace mitpar::sim

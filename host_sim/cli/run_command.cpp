#include "host_sim/cli/run_command.hpp"

#include <unistd.h>

#include <iostream>

#include "host_sim/cli/series_execution.hpp"
#include "host_sim/series/experiments.hpp"
#include "host_sim/series/make_plan.hpp"
#include "host_sim/series/run_config.hpp"

namespace mitpar::sim {
namespace {

std::string experiment_list() {
    std::string s;
    for (const std::string& n : series::experiment_names()) {
        s += (s.empty() ? "" : ", ") + n;
    }
    return s;
}

}  // namespace

int execute_run(const RunOptions& o, const RunnerFactory& factory, std::ostream& out,
                std::ostream& err, bool in_place_progress) {
    series::SeriesPlan plan;
    try {
        if (o.experiment.empty() == o.config_file.empty()) {
            err << "mitpar-sim run: give exactly one of --experiment NAME (" << experiment_list()
                << ") or --config FILE\n";
            return 2;
        }
        const series::RunConfig run =
            o.config_file.empty() ? series::run_config_for(series::find_experiment(o.experiment))
                                  : series::load_run_config_file(o.config_file);
        plan = series::make_plan(run, {o.assemblies, o.seed, o.baseline});
    } catch (const std::exception& e) {  // ConfigError, UnknownExperiment, invalid_argument
        err << "mitpar-sim run: " << e.what() << "\n";
        return 2;
    }
    cell::EngineFactory engine;
    try {
        engine = engine_factory(o.engine);
    } catch (const std::invalid_argument& e) {
        err << "mitpar-sim run: " << e.what() << "\n";
        return 2;
    }
    const SeriesResult r = execute_series(plan, factory, engine, o.out, o.plots,
                                          {out, err, err, in_place_progress, "mitpar-sim run"});
    if (!r.runner_built) {
        return 2;
    }
    return r.series_completed && r.files_written && r.plots_written ? 0 : 1;
}

void add_run_command(CLI::App& app, RunnerFactory factory, int& exit_code) {
    auto* cmd = app.add_subcommand(
        "run", "Run a series of assemblies on the simulated cell (thesis chapter 4 experiments)");
    // `./mitpar sim --assemblies 20` repeats options the script already gave: last wins.
    cmd->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    auto o = std::make_shared<RunOptions>();
    auto* experiment =
        cmd->add_option("--experiment", o->experiment, "Named experiment: " + experiment_list());
    auto* config = cmd->add_option("--config", o->config_file,
                                   "TOML run config ([learner], [plant], assemblies, seed, ...)")
                       ->check(CLI::ExistingFile);
    experiment->excludes(config);
    cmd->add_option("--assemblies", o->assemblies, "Assemblies in the series (default 150)")
        ->check(CLI::Range(1u, series::kMaxAssemblies));
    cmd->add_option("--seed", o->seed, "Seed of the series (default 1)");
    cmd->add_option("--baseline", o->baseline,
                    "Leading no-learning assemblies (default: the experiment's; basic 30)")
        ->check(CLI::Range(0u, series::kMaxAssemblies));
    cmd->add_option("--out", o->out, "Output directory (created; files overwritten)")
        ->capture_default_str();
    cmd->add_flag("!--no-plots", o->plots, "Skip the gnuplot PNGs");
    add_engine_options(*cmd, o->engine);
    cmd->callback([o, factory, &exit_code] {
        exit_code = execute_run(*o, factory, std::cout, std::cerr, isatty(STDERR_FILENO) == 1);
    });
}

}  // namespace mitpar::sim

#include "host_sim/cli/run_command.hpp"

#include <unistd.h>

#include <chrono>
#include <iostream>

#include "host_sim/plant/config_loader.hpp"
#include "host_sim/series/experiments.hpp"
#include "host_sim/series/make_plan.hpp"
#include "host_sim/series/plots.hpp"
#include "host_sim/series/progress.hpp"
#include "host_sim/series/run_config.hpp"
#include "host_sim/series/series_outputs.hpp"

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
    const std::unique_ptr<series::SeriesRunner> runner = factory ? factory(engine) : nullptr;
    if (!runner) {
        err << "mitpar-sim run: no SeriesRunner for the cell was given; nothing was run\n";
        return 2;
    }
    series::SeriesLog log;
    series::ProgressObserver progress(log, plan.total_assemblies(), err, in_place_progress);
    const auto wall_start = std::chrono::steady_clock::now();
    series::SeriesOutcome outcome;
    try {
        outcome = runner->run(plan, progress);
    } catch (const std::exception& e) {  // the cell did not come up: an image refused, a board
        progress.finish();
        err << "mitpar-sim run: " << e.what() << "\n";
        return 1;
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    progress.finish();

    int status = outcome.completed ? 0 : 1;
    if (!outcome.completed) {
        err << "mitpar-sim run: the series stopped after " << log.finished() << " of "
            << plan.total_assemblies() << " assemblies: " << outcome.error << "\n";
    }
    try {
        series::write_series_outputs(o.out, log, outcome,
                                     {plan.experiment, plan.seed, outcome.completed, outcome.error},
                                     wall);
    } catch (const std::exception& e) {
        err << "mitpar-sim run: " << e.what() << "\n";
        return 1;
    }
    out << "wrote " << o.out << "/{assemblies.csv,branch_points.csv,table.txt,summary.json"
        << (outcome.consoles.empty() ? "" : ",consoles/")
        << (outcome.timing_json.empty() ? "" : ",timing.json") << "}\n";
    if (o.plots) {
        try {
            const auto made = series::write_plots(log, o.out);
            if (made.empty()) {
                err << "mitpar-sim run: no plots: no complete 20-assembly window\n";
            }
            for (const auto& p : made) {
                out << "wrote " << p.string() << "\n";
            }
        } catch (const series::PlotError& e) {
            err << "mitpar-sim run: plots: " << e.what() << "\n";
            status = 1;
        }
    }
    return status;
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

#include "host_sim/cli/series_execution.hpp"

#include <chrono>
#include <optional>
#include <ostream>

#include "host_sim/series/learning_axes.hpp"
#include "host_sim/series/plots.hpp"
#include "host_sim/series/progress.hpp"
#include "host_sim/series/series_files.hpp"

namespace mitpar::sim {

bool runner_available(const RunnerFactory& factory) {
    return factory && factory({}) != nullptr;
}

SeriesResult execute_series(const series::SeriesPlan& plan, const RunnerFactory& factory,
                            const cell::EngineFactory& engine, const std::filesystem::path& out_dir,
                            bool plots, const SeriesStreams& s) {
    SeriesResult result;
    const std::unique_ptr<series::SeriesRunner> runner = factory ? factory(engine) : nullptr;
    if (!runner) {
        s.err << s.who << ": " << kNotBuiltIn << "\n";
        return result;
    }
    result.runner_built = true;
    std::optional<series::SeriesFiles> files;
    try {
        files.emplace(out_dir, plots, series::baseline_assemblies(plan));
    } catch (const std::exception& e) {
        s.err << s.who << ": " << e.what() << "\n";
        return result;
    }
    series::ProgressObserver progress(*files, plan.total_assemblies(), s.progress,
                                      s.in_place_progress);
    const auto wall_start = std::chrono::steady_clock::now();
    series::SeriesOutcome outcome;
    try {
        outcome = runner->run(plan, progress);
    } catch (const std::exception& e) {
        progress.finish();
        files->discard();
        s.err << s.who << ": " << e.what() << "\n";
        return result;
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    progress.finish();

    result.series_completed = outcome.completed;
    if (!outcome.completed) {
        s.err << s.who << ": the series stopped after " << files->log().finished() << " of "
              << plan.total_assemblies() << " assemblies: " << outcome.error << "\n";
    }
    try {
        files->finish(outcome,
                      {plan.experiment, plan.seed, outcome.completed, outcome.error,
                       series::baseline_assemblies(plan)},
                      wall);
    } catch (const std::exception& e) {
        s.err << s.who << ": " << e.what() << "\n";
        return result;
    }
    result.files_written = true;
    s.out << "wrote " << out_dir.string()
          << "/{assemblies.csv,branch_points.csv,table.txt,summary.json"
          << (outcome.consoles.empty() ? "" : ",consoles/")
          << (outcome.pegs_freed == 0 ? "" : ",operator.log")
          << (outcome.timing_json.empty() ? "" : ",timing.json") << "}\n";
    if (!plots) {
        result.plots_written = true;
        return result;
    }
    try {
        const auto made =
            series::render_plots(out_dir, files->plot_points(), series::baseline_assemblies(plan),
                                 files->visits_at_baseline());
        if (made.empty()) {
            s.err << s.who << ": no plots: no complete 20-assembly window\n";
        }
        for (const auto& p : made) {
            s.out << "wrote " << p.string() << "\n";
        }
        result.plots_written = true;
    } catch (const series::PlotError& e) {
        s.err << s.who << ": plots: " << e.what() << "\n";
    }
    return result;
}

}  // namespace mitpar::sim

// A series on the whole cell through the CellSeriesRunner `mitpar-sim run` uses, its
// output files written to a per-process temporary folder: for the series tests.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "host_sim/cell/cell_series_runner.hpp"
#include "host_sim/series/experiments.hpp"
#include "host_sim/series/learning_axes.hpp"
#include "host_sim/series/make_plan.hpp"
#include "host_sim/series/run_config.hpp"
#include "host_sim/series/series_log.hpp"
#include "host_sim/series/series_outputs.hpp"

namespace mitpar::cell::series_run {

namespace fs = std::filesystem;

inline series::SeriesPlan basic_plan(std::uint32_t assemblies, std::uint64_t seed,
                                     std::optional<std::uint32_t> baseline = {}) {
    return series::make_plan(series::run_config_for(series::find_experiment("basic")),
                             {assemblies, seed, baseline});
}

struct SeriesRun {
    series::SeriesOutcome outcome;
    series::SeriesSummary summary;
    fs::path dir;
};

// The native engine unless `engine` names another.
inline SeriesRun run_to(const series::SeriesPlan& plan, const std::string& name,
                        const EngineFactory& engine = {}) {
    CellSeriesRunner runner(CellRunnerOptions{engine});
    series::SeriesLog log;
    SeriesRun run;
    run.outcome = runner.run(plan, log);
    // Per process: other checkouts' test runs on the machine must not share the folder.
    run.dir =
        fs::path(::testing::TempDir()) / ("cell_series_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(run.dir);
    // No wall time: the files must be a function of the plan alone.
    run.summary =
        series::write_series_outputs(run.dir, log, run.outcome,
                                     {plan.experiment, plan.seed, run.outcome.completed,
                                      run.outcome.error, series::baseline_assemblies(plan)},
                                     0.0);
    return run;
}

inline std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// assemblies.csv's PI1 column (found by its header), one value per assembly; -1 where no
// full window starts.
inline std::vector<double> pi1_column(const std::string& csv) {
    std::istringstream lines(csv);
    std::string line;
    std::getline(lines, line);
    std::size_t column = 0;
    {
        std::istringstream header(line);
        std::string name;
        while (std::getline(header, name, ',') && name != "pi1") {
            ++column;
        }
    }
    std::vector<double> pi1;
    while (std::getline(lines, line)) {
        std::istringstream fields(line);
        std::string field;
        for (std::size_t i = 0; i <= column && std::getline(fields, field, ','); ++i) {
        }
        pi1.push_back(field.empty() ? -1.0 : std::stod(field));
    }
    return pi1;
}

inline constexpr const char* kFiles[] = {"assemblies.csv", "branch_points.csv", "table.txt",
                                         "summary.json"};

}  // namespace mitpar::cell::series_run

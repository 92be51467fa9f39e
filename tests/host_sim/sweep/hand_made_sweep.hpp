#pragma once
// Sweep folders made by hand for the sweep and merge tests: series points without a grid,
// and finished series (completion marker, summary.json through the real writer, an
// assemblies.csv with the PI1 values given).

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "host_sim/series/summary_json.hpp"
#include "host_sim/sweep/series_folder.hpp"
#include "host_sim/sweep/sweep_grid.hpp"

namespace mitpar::sweep::testing {

namespace fs = std::filesystem;

inline fs::path fresh_dir(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("mitpar_sweep_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

inline SweepPoint point(const std::string& experiment, std::uint64_t seed,
                        std::vector<std::pair<std::string, std::string>> overrides = {},
                        std::uint32_t assemblies = 150) {
    SweepPoint p;
    p.parameters = {experiment, std::move(overrides), seed, assemblies};
    p.group = group_name(experiment, p.parameters.overrides);
    p.folder = p.group + "_seed" + std::to_string(seed);
    p.settings = "experiment = '" + experiment + "'\n";
    p.plan.experiment = override_label(experiment, p.parameters.overrides);
    p.plan.seed = seed;
    return p;
}

// The fields of the README's results table, the rest left at their defaults.
struct HandSummary {
    bool completed = true;
    std::optional<double> success_after_50;
    std::optional<double> pi1_after_50;
    std::size_t distinct_states = 0;
    std::optional<double> median_branch_points;
    double wall_seconds = 1.0;
};

inline void write_finished_series(const fs::path& dir, const SweepPoint& p, const HandSummary& h,
                                  const std::vector<std::optional<double>>& pi1 = {}) {
    const fs::path folder = dir / p.folder;
    fs::create_directories(folder);
    series::SeriesSummary s;
    s.assemblies = p.parameters.assemblies;
    s.success_rate_after_50 = h.success_after_50;
    s.pi1_after_50 = h.pi1_after_50;
    s.distinct_states = h.distinct_states;
    s.median_branch_points_last_50 = h.median_branch_points;
    s.sim_seconds = 100.0;
    s.wall_seconds = h.wall_seconds;
    s.speedup = s.sim_seconds / h.wall_seconds;
    std::ofstream summary(folder / "summary.json");
    series::write_summary_json(s,
                               {p.plan.experiment, p.parameters.seed, h.completed,
                                h.completed ? "" : "the learner stopped"},
                               summary);
    std::ofstream csv(folder / "assemblies.csv");
    csv << "number,outcome,reason,necessary_x_moves,total_x_moves,new_states,states_visited,"
           "branch_points,sim_seconds,pi1,pi2\n";
    for (std::size_t i = 0; i < pi1.size(); ++i) {
        csv << i + 1 << ",inserted,none,1,1,0,1,1,1.000000,";
        if (pi1[i]) {
            csv << *pi1[i];
        }
        csv << ",\n";
    }
    summary.close();
    csv.close();
    mark_complete(folder, p);
}

}  // namespace mitpar::sweep::testing

#pragma once
// A sweep's grid: every experiment x every combination of the varied values x every seed,
// in that order (the last varied key and then the seed changing fastest), each a series
// with its plan and its folder under the sweep's --out:
//
//   basic_seed3                          experiment basic, seed 3
//   basic+learner.force_limit=2.5_seed3  the same with learner.force_limit = 2.5
//
// (characters other than letters, digits and . _ = + - become '-'). Each series' run config
// is the experiment, the sweep file's shared keys and its varied values, read by the run
// config's reader, so a key or value it would refuse in a run config is refused here,
// naming the file and line (or the flag).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "host_sim/series/series_plan.hpp"
#include "host_sim/sweep/sweep_spec.hpp"

namespace mitpar::sweep {

// What a series of a sweep is, as its folder's completion marker records it.
struct SeriesParameters {
    std::string experiment;
    std::vector<std::pair<std::string, std::string>> overrides;  // key, value as shown
    std::uint64_t seed = 0;
    std::uint32_t assemblies = 0;  // planned
    bool operator==(const SeriesParameters&) const = default;
};

struct SweepPoint {
    std::size_t index = 0;  // in the grid
    SeriesParameters parameters;
    std::string group;   // the folder name without the seed: one per experiment and override
    std::string folder;  // group + "_seed" + seed
    // What else makes a finished folder this series: the series' whole run config as TOML
    // and its phases (the marker holds it; a changed setting is another series).
    std::string settings;
    series::SeriesPlan plan;  // plan.experiment is the label (override_label)
};

// "learner.force_limit=2.5 learner.increment_z=0.03"; empty for none.
std::string overrides_text(const std::vector<std::pair<std::string, std::string>>& overrides);

// "basic" or "basic learner.force_limit=2.5 learner.increment_z=0.03".
std::string override_label(const std::string& experiment,
                           const std::vector<std::pair<std::string, std::string>>& overrides);

// The folder-name form of a group: experiment, then "+KEY=VALUE" per override.
std::string group_name(const std::string& experiment,
                       const std::vector<std::pair<std::string, std::string>>& overrides);

// Throws SweepError or plant::ConfigError naming what was wrong.
std::vector<SweepPoint> expand_grid(const SweepSpec& spec);

}  // namespace mitpar::sweep

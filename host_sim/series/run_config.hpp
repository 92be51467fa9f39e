#pragma once
// Run-config files (`mitpar-sim run --config FILE`), TOML like the plant's:
//
//   experiment = "hysteresis"   # optional base experiment (default "basic")
//   assemblies = 150            # 1..10000    (command line wins)
//   seed = 7                    # 0..2^53     (command line wins)
//   baseline = 30               # 0..10000 no-learning assemblies first
//   learning_before_bold = 100  # bold-move only: learning assemblies before the bold phase
//   [learner]                   # the learner console's `set KEY` keys, same names/ranges
//   force_limit = 2.5
//   state_set = "full7"
//   ranges.fx.levels = 8
//   [plant]                     # host_sim/plant/config_loader.hpp keys, `preset` included
//   preset = "steel_peg"
//
// Unknown keys, wrong types and out-of-range values throw plant::ConfigError naming the
// file, line, key and allowed range.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "firmware/learner/service_settings.hpp"
#include "host_sim/plant/plant_config.hpp"
#include "host_sim/series/experiments.hpp"

namespace mitpar::series {

inline constexpr std::uint32_t kMaxAssemblies = 10000;

struct RunConfig {
    Experiment experiment;  // the base experiment with the file's [learner] changes
    plant::PlantConfig plant;
    firmware::learner::ServiceSettings service;
    std::string source;  // the experiment name or the file
    std::optional<std::uint32_t> assemblies;
    std::optional<std::uint32_t> baseline;
    std::optional<std::uint64_t> seed;
};

// A named experiment as it stands (its preset plant, default service settings).
RunConfig run_config_for(const Experiment& experiment);

RunConfig load_run_config_file(const std::string& path);
RunConfig load_run_config_string(const std::string& text, const std::string& source_name);

// Every key a run config accepts, with its range (for documentation and `--help`).
std::vector<std::string> run_config_keys();

}  // namespace mitpar::series

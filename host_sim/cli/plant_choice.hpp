#pragma once
// The plant options every subcommand shares: --preset, --config, --seed.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "host_sim/plant/plant_config.hpp"

namespace mitpar::sim {

struct PlantChoice {
    std::string preset = "coke_can";
    std::string config_file;
    std::uint64_t seed = 1;
    bool list_keys = false;

    void add_options(CLI::App& app);
    // The preset, overridden by the config file when one is given (its own `preset` key wins).
    plant::PlantConfig load() const;
};

}  // namespace mitpar::sim

#pragma once
// The plant config loader on an already parsed TOML table, for files that hold a plant
// section among others (`[plant]` of a run config). Same keys and errors as
// config_loader.hpp; `base` is used unless the table has its own `preset`.

#include <toml++/toml.h>

#include <string>

#include "host_sim/plant/plant_config.hpp"

namespace mitpar::plant {

PlantConfig plant_config_from_table(const toml::table& table, const std::string& source,
                                    const PlantConfig& base);

}  // namespace mitpar::plant

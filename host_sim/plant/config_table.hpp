#pragma once
// The plant config loader on an already parsed TOML table, for files that hold a plant
// section among others (`[plant]` of a run config). Same keys and errors as
// config_loader.hpp; `base` is used unless the table has its own `preset`.
//
// `source` names where the table came from. A node that came from a document of its own
// (a value moved in from another file, or from a command-line flag) is named by that
// document instead: errors say where the value was written.

#include <toml++/toml.h>

#include <string>

#include "host_sim/plant/plant_config.hpp"

namespace mitpar::plant {

// "FILE:LINE:COLUMN" of a node or parse error: its own document's name if it has one, else
// `source`; without the line and column when the region has none.
std::string where(const std::string& source, const toml::source_region& region);

PlantConfig plant_config_from_table(const toml::table& table, const std::string& source,
                                    const PlantConfig& base);

}  // namespace mitpar::plant

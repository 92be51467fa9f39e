#pragma once
// The run-config reader on an already parsed TOML table, for files that hold a run config
// among other keys (a sweep file, host_sim/sweep/sweep_spec.hpp). Same keys and errors as
// run_config.hpp; a node from a document of its own is named by that document
// (host_sim/plant/config_table.hpp).

#include <toml++/toml.h>

#include <string>

#include "host_sim/series/run_config.hpp"

namespace mitpar::series {

RunConfig run_config_from_table(const toml::table& root, const std::string& source);

}  // namespace mitpar::series

#pragma once
// Plant configuration files in TOML, read with toml++. TOML over JSON because the files are
// written by hand (comments, no quoting of keys) and because toml++ keeps the source line and
// column of every value, so an error can name file, line, key and value as the conventions ask.
//
//   preset = "steel_peg"          # optional, applied first; the rest overrides it
//   [friction]
//   mu_static = 0.3
//   [axes.tilt]
//   coulomb = 1.2
//
// Unknown keys, wrong types and out-of-range values throw ConfigError naming the key and the
// allowed range. `config_keys()` lists every key with its range (for `--help`-style output).

#include <stdexcept>
#include <string>
#include <vector>

#include "host_sim/plant/plant_config.hpp"

namespace mitpar::plant {

class ConfigError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

PlantConfig load_config_file(const std::string& path);
PlantConfig load_config_string(const std::string& text, const std::string& source_name);
std::vector<std::string> config_keys();

}  // namespace mitpar::plant

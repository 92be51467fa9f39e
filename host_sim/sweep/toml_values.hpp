#pragma once
// The TOML handling the sweep shares between reading a sweep (sweep_spec.cpp) and making
// each series' run config (sweep_grid.cpp).

#include <toml++/toml.h>

#include <string>

namespace mitpar::sweep {

// Parses a document; a syntax error becomes a plant::ConfigError at NAME:LINE:COLUMN.
toml::table parse_toml(const std::string& text, const std::string& name);

// A value as folder names and tables show it: a string as it is, a float in its shortest
// form (0.3, 2.0), anything else as TOML.
std::string shown_value(const toml::node& value);

// A --vary value as TOML: itself if it is a TOML value (2.5, true, "x"), else quoted as a
// string (full7 -> "full7").
std::string toml_value_text(const std::string& value);

// `v = TEXT` parsed: the value is the table's "v".
toml::table parse_toml_value(const std::string& text);

// Puts `value` at the dotted `key` of `root` (learner.ranges.fx.levels), making the tables
// on the way and replacing what was there. Moving keeps the value's source position.
void put_at_key(toml::table& root, const std::string& key, toml::node&& value);

}  // namespace mitpar::sweep

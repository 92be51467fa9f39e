#pragma once
// What a sweep runs, from `mitpar-sim sweep`'s flags and an optional sweep file. A sweep
// file is a run config (host_sim/series/run_config.hpp) for every series of the sweep,
// with the grid's axes instead of `experiment` and `seed`:
//
//   experiments = ["basic", "bold-move"]   # default: every experiment
//   seeds = "1-10"                         # or [1, 2, 3], or 7 (host_sim/sweep/seed_list.hpp)
//   assemblies = 150                       # and any other run-config key: every series
//   [vary]                                 # run-config keys, a list of values each: the
//   learner.force_limit = [2.0, 2.5]       # grid takes every combination
//   plant.friction.mu_static = [0.3, 0.4]
//
// Flags win over the file: --experiments a,b; --seeds LIST; --assemblies N and --baseline N
// (as `run`'s); --vary KEY=V1,V2,... (replaces the file's list for KEY; a value that is
// not a TOML value is taken as a string). The keys and values themselves are checked when
// the grid is made (sweep_grid.hpp), by the run config's own reader.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mitpar::sweep {

// A sweep file as read: its name (for messages) and its text.
struct SweepFile {
    std::string name;
    std::string text;
};

// One varied run-config key and its values, in the order given.
struct VariedKey {
    std::string key;                 // e.g. "learner.force_limit"
    std::vector<std::string> shown;  // each value as folder names and tables show it
    // From the sweep file: its values are taken from the file for each series, so errors
    // name the file's line. From a flag: `toml` holds each value as TOML text.
    bool from_file = false;
    std::vector<std::string> toml;
    std::string flag;  // the --vary flag as given, for messages
};

struct SweepSpec {
    std::vector<std::string> experiments;
    std::vector<std::uint64_t> seeds;
    std::optional<std::uint32_t> assemblies;  // from the command line (wins over the file)
    std::optional<std::uint32_t> baseline;
    std::optional<SweepFile> file;
    std::vector<VariedKey> varied;
};

struct SweepFlags {
    std::string experiments;        // "basic,bold-move"; empty: the file's, else every one
    std::string seeds;              // empty: the file's
    std::vector<std::string> vary;  // "KEY=V1,V2"
    std::optional<std::uint32_t> assemblies;
    std::optional<std::uint32_t> baseline;
};

// Throws SweepError (or plant::ConfigError for a sweep file's TOML syntax) naming the flag
// or the file, line and key.
SweepSpec make_sweep_spec(const std::optional<SweepFile>& file, const SweepFlags& flags);

// Throws SweepError if the file cannot be read.
SweepFile read_sweep_file(const std::string& path);

// The top-level keys of a sweep file that are the grid's, not every series' run config.
inline constexpr const char* kGridKeys[] = {"experiments", "seeds", "vary"};

}  // namespace mitpar::sweep

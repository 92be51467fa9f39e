#pragma once
// From a run config and the command line's numbers to the plan the cell runs. The
// command line wins over the file, the file over the experiment's defaults.

#include <cstdint>
#include <optional>

#include "host_sim/series/run_config.hpp"
#include "host_sim/series/series_plan.hpp"

namespace mitpar::series {

inline constexpr std::uint32_t kDefaultAssemblies = 150;  // §4.2: "until 150 assemblies"
inline constexpr std::uint64_t kDefaultSeed = 1;

struct PlanOverrides {
    std::optional<std::uint32_t> assemblies;
    std::optional<std::uint64_t> seed;
    std::optional<std::uint32_t> baseline;
};

// Throws std::invalid_argument if the phases do not fit in the assemblies.
SeriesPlan make_plan(const RunConfig& run, const PlanOverrides& overrides);

}  // namespace mitpar::series

#pragma once
// summary.json: the SeriesSummary fields in a fixed order (series_summary.hpp defines
// them), numbers rounded to 6 decimals, null for an undefined value, 2-space indent.

#include <iosfwd>
#include <string>

#include "host_sim/series/series_summary.hpp"

namespace mitpar::series {

struct SummaryContext {
    std::string experiment;  // the plan's experiment (name or "config:FILE")
    std::uint64_t seed = 0;
    bool completed = true;
    std::string error;                      // the runner's, when !completed
    std::uint32_t baseline_assemblies = 0;  // baseline_assemblies(plan): where learning starts
};

void write_summary_json(const SeriesSummary& summary, const SummaryContext& context,
                        std::ostream& out);

}  // namespace mitpar::series

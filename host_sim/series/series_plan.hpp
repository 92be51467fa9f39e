#pragma once
// What one `mitpar-sim run` asks the cell to do: a series of assemblies on one learned
// table, in phases that differ only in the learner's configuration.

#include <cstdint>
#include <string>
#include <vector>

#include "firmware/learner/service_settings.hpp"
#include "host_sim/plant/plant_config.hpp"
#include "learner/config.hpp"

namespace mitpar::series {

struct SeriesPhase {
    std::string name;  // "baseline", "learning" or "bold"
    std::uint32_t assemblies = 0;
    learner::LearnerConfig learner;
    // false for the §4.2 baseline: "no force state/corrective move information was
    // collected", so the phase neither consults (use_experience off) nor stores moves.
    bool store_moves = true;
};

struct SeriesPlan {
    std::string experiment;  // the experiment's name, or "config:<file>"
    std::uint64_t seed = 1;  // every random draw of the series derives from it
    plant::PlantConfig plant;
    firmware::learner::ServiceSettings service;  // start/retract positions; seed = `seed`
    // Run in order, one table carried across them, assembly numbers 1..total.
    std::vector<SeriesPhase> phases;

    std::uint32_t total_assemblies() const {
        std::uint32_t n = 0;
        for (const SeriesPhase& p : phases) {
            n += p.assemblies;
        }
        return n;
    }
};

}  // namespace mitpar::series

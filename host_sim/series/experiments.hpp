#pragma once
// The named experiments of thesis chapter 4 (`mitpar-sim run --experiment NAME`). Each is
// the basic algorithm (§4.2) with the changes its test made; experiments.cpp cites the
// section for every setting.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "host_sim/series/series_plan.hpp"
#include "learner/config.hpp"

namespace mitpar::series {

struct Experiment {
    std::string name;
    std::string thesis;  // where the settings come from, e.g. "Test3, §4.3.2"
    std::string description;
    std::string thesis_result;       // what the thesis reports for the test, in a few words
    learner::LearnerConfig learner;  // LearnerConfig defaults with the test's changes
    std::string plant_preset;        // host_sim/plant/presets
    std::uint32_t baseline = 0;      // leading no-learning assemblies (§4.2 used 30)
    // Test10: assemblies learned (with `learner`) before the bold phase; 0 = no bold phase.
    std::uint32_t learning_before_bold = 0;
};

class UnknownExperiment : public std::invalid_argument {
  public:
    using std::invalid_argument::invalid_argument;
};

std::vector<std::string> experiment_names();
// Throws UnknownExperiment naming every valid name.
const Experiment& find_experiment(const std::string& name);

// The phases of a series of `assemblies` in all: `baseline` no-learning assemblies, then
// learning, then for Test10 the bold phase. Throws std::invalid_argument if they do not fit.
std::vector<SeriesPhase> phases_for(const Experiment& experiment,
                                    const learner::LearnerConfig& learner, std::uint32_t assemblies,
                                    std::uint32_t baseline);

}  // namespace mitpar::series

#include "host_sim/series/make_plan.hpp"

namespace mitpar::series {

SeriesPlan make_plan(const RunConfig& run, const PlanOverrides& o) {
    const std::uint32_t assemblies =
        o.assemblies.value_or(run.assemblies.value_or(kDefaultAssemblies));
    const std::uint32_t baseline =
        o.baseline.value_or(run.baseline.value_or(run.experiment.baseline));
    SeriesPlan plan;
    plan.experiment = run.source;
    plan.seed = o.seed.value_or(run.seed.value_or(kDefaultSeed));
    plan.plant = run.plant;
    plan.service = run.service;
    plan.service.seed = plan.seed;
    plan.phases = phases_for(run.experiment, run.experiment.learner, assemblies, baseline);
    return plan;
}

}  // namespace mitpar::series

#include "host_sim/series/summary_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <ostream>

namespace mitpar::series {
namespace {

using Json = nlohmann::ordered_json;  // keeps insertion order: a stable file

Json rounded(double v) {
    return std::round(v * 1e6) / 1e6;
}

template <typename T>
Json optional(const std::optional<T>& v) {
    if (!v) {
        return nullptr;
    }
    if constexpr (std::is_floating_point_v<T>) {
        return rounded(*v);
    } else {
        return *v;
    }
}

}  // namespace

void write_summary_json(const SeriesSummary& s, const SummaryContext& context, std::ostream& out) {
    Json j;
    j["experiment"] = context.experiment;
    j["seed"] = context.seed;
    j["completed"] = context.completed;
    j["error"] = context.completed ? Json(nullptr) : Json(context.error);
    j["assemblies"] = s.assemblies;
    j["success_rate"] = optional(s.success_rate);
    j["success_rate_after_50"] = optional(s.success_rate_after_50);
    j["converged_at"] = optional(s.converged_at);
    j["learning_assemblies_to_pi1_0_8"] = optional(s.learning.learning_assemblies_to_pi1_0_8);
    j["learning_assemblies_to_pi1_0_9"] = optional(s.learning.learning_assemblies_to_pi1_0_9);
    j["coverage_visits_90"] = optional(s.learning.coverage_visits_90);
    j["visits_per_assembly"] = optional(s.learning.visits_per_assembly);
    j["pi1_after_50"] = optional(s.pi1_after_50);
    j["distinct_states"] = s.distinct_states;
    j["state_visits"] = s.state_visits;
    j["states_first_seen_in_first_20"] = optional(s.states_first_seen_in_first_20);
    j["median_branch_points_last_50"] = optional(s.median_branch_points_last_50);
    j["sim_seconds"] = rounded(s.sim_seconds);
    j["wall_seconds"] = rounded(s.wall_seconds);
    j["speedup"] = optional(s.speedup);
    out << j.dump(2) << '\n';
}

}  // namespace mitpar::series

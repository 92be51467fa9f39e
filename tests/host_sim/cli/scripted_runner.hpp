#pragma once
// A SeriesRunner standing in for the cell in the CLI tests: it replays one inserted
// assembly per planned assembly (one branch point each, key {n, 0, 0, 0, 0}) and records
// the plan it was given. What it reports depends on the plan's seed (total X moves 2 for
// even seeds, 3 for odd ones), so series of different seeds differ, and on nothing else.

#include <memory>

#include "host_sim/cli/cell_runner.hpp"
#include "host_sim/series/series_runner.hpp"

namespace mitpar::sim::testing {

class ScriptedRunner : public series::SeriesRunner {
  public:
    explicit ScriptedRunner(series::SeriesPlan* seen = nullptr) : seen_(seen) {}
    series::SeriesOutcome run(const series::SeriesPlan& plan,
                              series::SeriesObserver& observer) override {
        if (seen_ != nullptr) {
            *seen_ = plan;
        }
        const std::uint32_t total = plan.total_assemblies();
        for (std::uint32_t n = 1; n <= total; ++n) {
            protocol::AssemblyRecord r;
            r.number = n;
            r.outcome = protocol::AssemblyOutcome::kStarted;
            observer.on_assembly(r, n * 1'000'000);
            r.outcome = protocol::AssemblyOutcome::kInserted;
            r.necessary_x_moves = 2;
            r.total_x_moves = 2 + static_cast<std::uint32_t>(plan.seed % 2);
            r.states_visited = r.branch_points = r.new_states = 1;
            observer.on_assembly(r, n * 1'000'000 + 500'000);
            protocol::BranchPointRecord b;
            b.assembly = n;
            b.key_count = 5;
            b.key[0] = static_cast<std::int32_t>(n);
            b.net_x = 2;
            observer.on_branch_point(b);
        }
        series::SeriesOutcome o;
        o.completed = true;
        o.sim_time_us = total * 1'000'000 + 500'000;
        return o;
    }

  private:
    series::SeriesPlan* seen_;
};

inline RunnerFactory scripted(series::SeriesPlan* seen = nullptr) {
    return [seen](const cell::EngineFactory&) { return std::make_unique<ScriptedRunner>(seen); };
}

}  // namespace mitpar::sim::testing

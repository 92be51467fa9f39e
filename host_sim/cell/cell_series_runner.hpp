// The series runner of `mitpar-sim run` on the simulated cell. It drives the learner the
// way a user does at its terminal: for each phase of the plan `set KEY VALUE` for every
// key of the learner's key table (firmware/learner/config_keys.hpp) that differs from what
// the learner holds, then `start N`, and waits for the N results in the assembly log on
// the memory board; at the end `table dump`. A phase that stores no moves (the §4.2
// baseline) is followed by `table load` of an empty table, so what it visited is not kept.
// Assembly numbers run 1..total across the phases (each `start` counts from 1 again).
#pragma once

#include <cstdint>

#include "host_sim/cell/cell.hpp"
#include "host_sim/series/series_runner.hpp"

namespace mitpar::cell {

// The cell's scheduling for series: every background loop once per simulated
// millisecond (the images' consoles and message polls need no more; the servo loop and
// the JR3 words keep their own interrupts).
engine::SchedulerConfig series_scheduler();

struct CellRunnerOptions {
    EngineFactory engine;  // empty: the native engine on series_scheduler()
    // An assembly that takes longer than this (simulated) stops the series.
    engine::SimTime assembly_limit = 900 * engine::kSecond;
};

class CellSeriesRunner final : public series::SeriesRunner {
  public:
    explicit CellSeriesRunner(CellRunnerOptions options = {});
    series::SeriesOutcome run(const series::SeriesPlan& plan,
                              series::SeriesObserver& observer) override;

    // Simulated seconds of the last run (for the speed-up figure).
    double last_sim_seconds() const { return last_sim_seconds_; }

  private:
    CellRunnerOptions options_;
    double last_sim_seconds_ = 0.0;
};

}  // namespace mitpar::cell

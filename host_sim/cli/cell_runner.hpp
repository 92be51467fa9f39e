#pragma once
// Where `mitpar-sim run` gets its SeriesRunner: the simulated cell on the chosen engine.
// Tests that only check the options hand `run` no factory; it then refuses (exit 2)
// rather than inventing results.

#include <functional>
#include <memory>

#include "host_sim/cell/cell_engine.hpp"
#include "host_sim/series/series_runner.hpp"

namespace mitpar::sim {

using RunnerFactory =
    std::function<std::unique_ptr<series::SeriesRunner>(const cell::EngineFactory& engine)>;

std::unique_ptr<series::SeriesRunner> make_cell_runner(const cell::EngineFactory& engine);

}  // namespace mitpar::sim

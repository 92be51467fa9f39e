#pragma once
// Where `mitpar-sim run` gets its SeriesRunner. The simulated cell (branch `cell`)
// replaces cell_runner.cpp to return its implementation; until then there is none and
// `run` says so (exit 2) rather than inventing results.

#include <functional>
#include <memory>

#include "host_sim/series/series_runner.hpp"

namespace mitpar::sim {

using RunnerFactory = std::function<std::unique_ptr<series::SeriesRunner>()>;

// Null while the cell simulation is not built in.
std::unique_ptr<series::SeriesRunner> make_cell_runner();

}  // namespace mitpar::sim

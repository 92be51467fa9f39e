#include "host_sim/cli/cell_runner.hpp"

#include "host_sim/cell/cell_series_runner.hpp"

namespace mitpar::sim {

std::unique_ptr<series::SeriesRunner> make_cell_runner(const cell::EngineFactory& engine) {
    return std::make_unique<cell::CellSeriesRunner>(cell::CellRunnerOptions{engine});
}

}  // namespace mitpar::sim

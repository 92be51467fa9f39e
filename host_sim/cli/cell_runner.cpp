#include "host_sim/cli/cell_runner.hpp"

namespace mitpar::sim {

std::unique_ptr<series::SeriesRunner> make_cell_runner() {
    return nullptr;  // the cell engineer returns the lockstep cell's runner here
}

}  // namespace mitpar::sim

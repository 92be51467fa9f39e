#include "host_sim/plant/initial_errors.hpp"

#include "host_sim/plant/rng.hpp"

namespace mitpar::plant {

InitialErrors draw_initial_errors(const InitialErrorParams& params, double clearance,
                                  std::uint64_t seed) {
    Rng rng(seed);
    InitialErrors e;
    e.theta = rng.clipped_gaussian(0.5 * params.theta_limit);
    e.x = rng.clipped_gaussian(0.5 * params.x_fraction * 0.5 * clearance);
    return e;
}

}  // namespace mitpar::plant

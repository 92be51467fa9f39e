#pragma once
// Initial part errors of an assembly (thesis §2.4.1 and App. C.4): Θ from a Gaussian with the
// tails clipped at 2σ (±5° by default), X up to half the clearance (clipped Gaussian too, the
// thesis' one distribution for "random initial position errors"). Every draw from a seed.

#include <cstdint>

namespace mitpar::plant {

struct InitialErrorParams {
    double theta_limit = 5.0 * 3.14159265358979323846 / 180.0;  // rad, = 2 sigma
    double x_fraction = 1.0;  // X limit as a fraction of half the clearance (D - d) / 2
};

struct InitialErrors {
    double theta = 0.0;  // rad, hole tilt relative to the peg
    double x = 0.0;      // in, hole offset along X
};

InitialErrors draw_initial_errors(const InitialErrorParams& params, double clearance,
                                  std::uint64_t seed);

}  // namespace mitpar::plant

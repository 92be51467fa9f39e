#pragma once
// The probe's summary against the thesis' Figure 4.1: per hole tilt, the mean and sd of Fx,
// Ft, dFx/dZ and dFt/dZ over the approaches that reached the force limit, each beside
// Figure 4.1's where the figure gives that tilt (1° and 1.5°), and the 1.5° over 1° ratio
// of the derivatives, which the wall's slope sets (tan 1.5° / tan 1° = 1.50; Figure 4.1:
// 10.19 / 6.78).

#include <iosfwd>
#include <vector>

#include "host_sim/cell/cell_probe.hpp"

namespace mitpar::sim {

struct MeanSd {
    double mean = 0.0;
    double sd = 0.0;
};
// The population sd, as Figure 4.1 gives it.
MeanSd mean_sd(const std::vector<double>& values);

void print_figure_4_1_comparison(const cell::ProbeResult& result, std::ostream& out);

}  // namespace mitpar::sim

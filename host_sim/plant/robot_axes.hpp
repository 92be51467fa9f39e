#pragma once
// The six MITPAR axes (hal/axis.hpp) as thesis App. A.3 describes them, with their transmissions,
// and where the planar contact model reads them. Motor and load numbers not in the thesis are
// estimates, marked.

#include <array>

#include "hal/axis.hpp"
#include "host_sim/plant/axis.hpp"

namespace mitpar::plant {

// Defaults: X, Y ball screws with 1 in lead; Z rack and pinion, 1 in pitch diameter; Spin
// direct; Pan 10:1 and Tilt 15:1 spur gears. All encoders 4000 counts per motor rev (a
// 1000-line encoder at x4), which gives the thesis' 60,000 counts/rev on Tilt (15 x 4000,
// 0.0001 rad/count, §4.1) and 0.00025 in/count on X, Y (the "0.0005 inch (2 encoder counts)"
// of App. A.3).
std::array<AxisParams, hal::kAxisCount> mitpar_axes();

}  // namespace mitpar::plant

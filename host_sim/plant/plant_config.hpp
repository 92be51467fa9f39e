#pragma once
// Everything that defines a plant. Presets (presets.hpp) fill it; a config file
// (config_loader.hpp) overrides it.

#include <array>
#include <string>

#include "host_sim/plant/initial_errors.hpp"
#include "host_sim/plant/jr3_sensor.hpp"
#include "host_sim/plant/peg_equilibrium.hpp"
#include "host_sim/plant/robot_axes.hpp"

namespace mitpar::plant {

struct PlantConfig {
    std::string name = "coke_can";
    PegModel model;
    std::array<AxisParams, kAxisCount> axes = mitpar_axes();
    Jr3Params sensor;
    double sensor_offset = 3.45;  // in, sensor origin above the peg tip, on the peg axis
    InitialErrorParams initial_errors;
    double start_height = 0.25;  // in, peg tip above the hole mouth with all axes at zero
    // The Tilt axis lies this far below the hole's mouth (a welding table, §3.1.1). Not given
    // in the thesis, but its X–Θ coupling (App. D: x_grip += 4·Θ step) only keeps the peg
    // on the mouth, as §2.4.2 needs, if a Tilt move carries the mouth 4 in per radian.
    double tilt_axis_below_mouth = 4.0;
};

}  // namespace mitpar::plant

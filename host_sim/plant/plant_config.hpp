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
    std::array<AxisParams, hal::kAxisCount> axes = mitpar_axes();
    Jr3Params sensor;
    double sensor_offset = 3.45;  // in, sensor origin above the peg tip, on the peg axis
    InitialErrorParams initial_errors;
    double start_height = 0.25;  // in, peg tip above the hole mouth with all axes at zero
    // The Tilt axis lies this far under the centre of the mouth, so a turn of the table
    // swings the mouth sideways by about tilt_axis_depth × angle. 0 turns the hole about its
    // mouth. The presets put it at the hole's bottom, 4 in down for the coke can: App. D
    // follows every Θ step with 4 in of X per rad, and §4.3.4 says that without an X error
    // "the bottom of the peg always starts out over the bottom of the hole".
    double tilt_axis_depth = 0.0;  // in
};

}  // namespace mitpar::plant

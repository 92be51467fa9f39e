#pragma once
// Named plants from the thesis.
//   coke_can     2.60 in can in a 2.70 in hole (clearance ratio ~0.04, §3.2, §4.2); stiffness
//                at the peg 600 lb/in and 300 in·lb/deg (§4.3.6)
//   steel_peg    1.000 in steel peg, clearance ratio 0.005 (§3.2), same robot stiffness
//   steel_peg_compliant  the steel peg on a wrist of 25 in·lb/deg (§4.4's "more compliance")
//   test7_wrist  the coke can on the passive compliant wrist of Test7: 5 lb/in, 1 in·lb/deg

#include <string>
#include <vector>

#include "host_sim/plant/plant_config.hpp"

namespace mitpar::plant {

std::vector<std::string> preset_names();
// Throws std::invalid_argument naming the known presets.
PlantConfig preset(const std::string& name);

}  // namespace mitpar::plant

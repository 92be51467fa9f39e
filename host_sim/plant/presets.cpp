#include "host_sim/plant/presets.hpp"

#include <stdexcept>

#include "host_sim/plant/units.hpp"

namespace mitpar::plant {
namespace {

PlantConfig coke_can() {
    PlantConfig c;
    c.name = "coke_can";
    c.model.peg = {2.60, 4.83};  // a 12 oz can
    // Depth: not in the thesis; deep enough for two-point contact above 1.5° (§4.1 tilts),
    // and the 4 in that puts the bottom on the tilt axis (plant_config.hpp). The can's
    // bottom tapers from the 2.60 in body to a ~2.06 in standing ring over ~0.35 in: the
    // lead-in that lets it find a mouth the tilt has swung up to 0.35 in aside. The 2-D
    // model chamfers the hole, not the peg, so the taper is the mouth's chamfer here.
    c.model.hole = {2.70, 4.0, 0.27, 0.35};
    c.tilt_axis_depth = 4.0;
    // Can on aluminium; the thesis gives no coefficient. Friction ~10% of force (§3.1.3).
    c.model.friction = {0.25, 0.20, false, 0.10};
    c.model.compliance = {600.0, 2000.0, 300.0 * 180.0 / kPi, 3.45};
    c.model.stiffness = {2.0e4, 2.0e4};  // a thin-walled can: soft surface
    // Sensor and centre of compliance 3.45 in above the tip: the one-point torque/force
    // ratio of Figure 4.1 (Ft/Fx ~ -3.44 in at both 1° and 1.5°).
    c.sensor_offset = 3.45;
    return c;
}

PlantConfig steel_peg() {
    PlantConfig c = coke_can();
    c.name = "steel_peg";
    c.model.peg = {1.000, 3.0};  // §4.4: "a 3.0 inch long ... steel peg"
    // "a 2.0 inch long, 1.005 inch in diameter aluminum hole", its bottom on the tilt axis
    // as for the can. The lead-in (a 0.15 in chamfer) is not in the thesis: §4.4 says the
    // algorithm "would typically correct for nearly all of the error before failing", so
    // the peg found the mouth despite the up to 0.17 in the tilt swings it aside.
    c.model.hole = {1.005, 2.0, 0.15, 0.15};  // clearance ratio 0.005
    c.tilt_axis_depth = 2.0;
    c.model.friction = {0.35, 0.30, false, 0.10};  // steel on aluminium, dry
    c.model.stiffness = {1.0e5, 1.0e5};
    c.model.compliance.centre = 3.0;
    c.sensor_offset = 3.0;
    return c;
}

// The steel peg on a wrist compliant in rotation (25 in·lb/deg instead of the arm's 300),
// §4.4's "more compliance in the system". The tilt table's servo (about 5200 in·lb/rad)
// is in series with it, so a 0.002 rad Θ step against a peg the bore holds changes Fθ by
// about 2.2 in·lb instead of 8: about half the 4 in·lb between -2 and +2 that the force
// limit leaves, so the search's steps land in that window instead of jumping over it (the
// point §4.4 says was "passed over"), with room for the table's stiction (about 0.0009 rad).
PlantConfig steel_peg_compliant() {
    PlantConfig c = steel_peg();
    c.name = "steel_peg_compliant";
    c.model.compliance.ktheta = 25.0 * 180.0 / kPi;
    return c;
}

PlantConfig test7_wrist() {
    PlantConfig c = coke_can();
    c.name = "test7_wrist";
    c.model.compliance.kx = 5.0;
    c.model.compliance.ktheta = 1.0 * 180.0 / kPi;
    // Not in the thesis: a sandwich mount is much stiffer in compression than in shear (20x
    // the 5 lb/in assumed), so that the bottom still gives the 10 lb finish force within the
    // Z error; the rigid peg's 2000 lb/in would meet the lead-in at 400 lb per 0.200 in step.
    c.model.compliance.kz = 100.0;
    return c;
}

}  // namespace

std::vector<std::string> preset_names() {
    return {"coke_can", "steel_peg", "steel_peg_compliant", "test7_wrist"};
}

PlantConfig preset(const std::string& name) {
    if (name == "coke_can") {
        return coke_can();
    }
    if (name == "steel_peg") {
        return steel_peg();
    }
    if (name == "steel_peg_compliant") {
        return steel_peg_compliant();
    }
    if (name == "test7_wrist") {
        return test7_wrist();
    }
    throw std::invalid_argument("unknown preset '" + name +
                                "' (known: coke_can, steel_peg, steel_peg_compliant, test7_wrist)");
}

}  // namespace mitpar::plant

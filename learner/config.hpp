#pragma once

#include <cstdint>

#include "learner/state_space.hpp"

namespace mitpar::learner {

// Everything the algorithm can be told. Defaults are the thesis numbers (DESIGN.md §6);
// the state ranges, like the thesis' (§2.3), are starting points to be tuned so that the
// measurements span them. Units: inches, radians, lb, in·lb.
struct LearnerConfig {
    double increment_z = 0.025;      // NAP step (§4.1 tests used 0.025 in)
    double increment_x = 0.010;      // corrective X move (§2.4.2)
    double increment_theta = 0.001;  // corrective Θ move, rad (§2.4.2)
    double x_theta_coupling = 4.0;   // X moved per rad of Θ move: 4 x INCREMENT_IN_T per step
    double force_limit = 2.0;        // eq. 2.1 FORCE-LIMIT, lb
    double torque_arm = 1.0;         // eq. 2.1 "1 inch x Fθ", in
    bool hysteresis = false;         // Test4: correct until below lower_force_limit
    double lower_force_limit = 0.5;  // Test4 used 2 and 0.5
    double z_finish_position = 0.0;  // Z_FINISH_POSITION: the bottom of the hole
    double largest_z_error = 0.050;  // LARGEST_EXPECTED_Z_ERROR
    double finish_force = 10.0;      // Z_FINISH_FORCE (5 x the side-contact Fz, §2.4.1)
    StateSet state_set = StateSet::kDefault5;
    // Fx and Fθ from the §4.1 probe (`mitpar-sim probe`, coke can, 1-5°): at the limit
    // |Fx| 0.44-1.32 lb and |Fθ| 1.5-4.1 in·lb, sd <= 0.07 lb / 0.22 in·lb. The old ±2 in·lb
    // put every Fθ in bin 0 or 5.
    StateRanges ranges = {{
        {-1.5, 1.5, 6},      // Fx, lb
        {-2.0, 2.0, 6},      // Fz, lb
        {-4.5, 4.5, 6},      // Fθ, in·lb
        {-40.0, 40.0, 6},    // ΔFx/ΔZ, lb/in
        {-10.0, 10.0, 6},    // ΔFz/ΔZ, lb/in
        {-120.0, 120.0, 6},  // ΔFθ/ΔZ, in·lb/in
        {0.0, 3.0, 6},       // Z, in
    }};
    bool flexible_range = false;  // Test3
    bool use_experience = true;   // consult the table (the first 30 of §4.2 did not)
    bool bold_move = false;       // Test10
    // Θ made by a bold move per inch of X correction (the table stores X only; X and Θ
    // are coupled, §2.4.2): by default the inverse of the X–Θ coupling.
    double bold_theta_per_x = 0.25;
    // Safety net the thesis did not need: corrective moves allowed at one branch point.
    std::uint32_t max_moves_per_branch_point = 400;
};

// The first field that is out of range, or kNone.
enum class ConfigField : std::uint8_t {
    kNone,
    kIncrementZ,
    kIncrementX,
    kIncrementTheta,
    kXThetaCoupling,
    kForceLimit,
    kTorqueArm,
    kLowerForceLimit,
    kZFinishPosition,
    kLargestZError,
    kFinishForce,
    kStateSet,
    kRangeFx,
    kRangeFz,
    kRangeFtheta,
    kRangeDFxDz,
    kRangeDFzDz,
    kRangeDFthetaDz,
    kRangeZ,
    kBoldThetaPerX,
    kMaxMovesPerBranchPoint,
};

inline constexpr std::int32_t kMaxLevels = 100;  // §2.3: "a discretization level of 100"

ConfigField validate(const LearnerConfig& config);
const char* field_name(ConfigField field);

}  // namespace mitpar::learner

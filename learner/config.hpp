#pragma once

#include <cstdint>

#include "learner/state_space.hpp"

namespace mitpar::learner {

// Everything the algorithm can be told. Defaults are the thesis' numbers where it gives
// them (each names its section); the state ranges, like the thesis' (§2.3), are set so
// that the measurements span them. Units: inches, radians, lb, in·lb. How the defaults the
// thesis does not give were chosen, with the measurements: docs/tuning.md.
struct LearnerConfig {
    // NAP step, in. §2.4.1: "the increments were chosen so that the forces in X and Θ would
    // never be more than 1 lb or 1 inch-lb above the maximum allowed by the force limit".
    // 0.020 in keeps one step on the coke can's lead-in (600 lb/in across the peg) inside the
    // JR3's range.
    double increment_z = 0.020;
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
    // Per state: {min, max, levels}. Each range spans the values its state takes in an
    // assembly of the coke can, as §2.3 says the thesis set them ("the ranges were adjusted
    // so that the state measurements spanned the range of each of the states"): Fx and Fθ
    // cover what the §4.1 probe (`mitpar-sim probe`) reads at the force limit and what the
    // lead-in and two-point contacts add; the derivatives' are wide enough that the two end
    // bins do not take most of the branch points.
    StateRanges ranges = {{
        {-1.5, 1.5, 6},      // Fx, lb
        {-2.0, 2.0, 6},      // Fz, lb
        {-4.5, 4.5, 6},      // Fθ, in·lb
        {-80.0, 80.0, 6},    // ΔFx/ΔZ, lb/in
        {-10.0, 10.0, 6},    // ΔFz/ΔZ, lb/in
        {-240.0, 240.0, 6},  // ΔFθ/ΔZ, in·lb/in
        {0.0, 3.0, 6},       // Z, in
    }};
    bool flexible_range = false;  // Test3
    bool use_experience = true;   // consult the table (the first 30 of §4.2 did not)
    bool bold_move = false;       // Test10
    // Θ made by a bold move per inch of stored X correction, rad/in (the table stores X
    // only; X and Θ are coupled, §2.4.2). With the table turning about the hole's bottom
    // and every Θ step carrying x_theta_coupling of X, the search's explicit X ends up about
    // -coupling × its Θ: the default is -1/coupling. The bold Θ steps carry their coupled X
    // too, as the search's do.
    double bold_theta_per_x = -0.25;
    // How a rejected corrective step is left (the forces rose after it). Appendix D's code
    // (arms 3, 5, 9, 11) keeps it: the next Θ branch starts where the step left the peg, a
    // Θ reversal turns round where it is, and the kept X step is recorded as a move made in
    // that direction; only the change of X direction (arm 7) undoes everything. The text of
    // §2.4.2 ("the move is undone") takes every branch back to its best point instead. The
    // code is what produced chapter 4's results: a learned X direction then moves the peg
    // one step towards the NAP at every branch point that Θ resolves.
    bool keep_rejected_steps = true;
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

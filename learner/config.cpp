#include "learner/config.hpp"

#include <cmath>

namespace mitpar::learner {

namespace {

bool positive(double v) {
    return std::isfinite(v) && v > 0.0;
}

bool valid_range(const StateRange& r) {
    return std::isfinite(r.min) && std::isfinite(r.max) && r.min < r.max && r.levels >= 2 &&
           r.levels <= kMaxLevels;
}

}  // namespace

ConfigField validate(const LearnerConfig& c) {
    if (!positive(c.increment_z)) {
        return ConfigField::kIncrementZ;
    }
    if (!positive(c.increment_x)) {
        return ConfigField::kIncrementX;
    }
    if (!positive(c.increment_theta)) {
        return ConfigField::kIncrementTheta;
    }
    if (!std::isfinite(c.x_theta_coupling)) {
        return ConfigField::kXThetaCoupling;
    }
    if (!positive(c.force_limit)) {
        return ConfigField::kForceLimit;
    }
    if (!positive(c.torque_arm)) {
        return ConfigField::kTorqueArm;
    }
    if (c.hysteresis && !(positive(c.lower_force_limit) && c.lower_force_limit < c.force_limit)) {
        return ConfigField::kLowerForceLimit;
    }
    if (!std::isfinite(c.z_finish_position)) {
        return ConfigField::kZFinishPosition;
    }
    if (!(std::isfinite(c.largest_z_error) && c.largest_z_error >= 0.0)) {
        return ConfigField::kLargestZError;
    }
    if (!positive(c.finish_force)) {
        return ConfigField::kFinishForce;
    }
    if (static_cast<std::uint8_t>(c.state_set) > static_cast<std::uint8_t>(StateSet::kTest6)) {
        return ConfigField::kStateSet;
    }
    // Only the quantities of the chosen set need a usable range.
    const StateSetLayout layout = layout_of(c.state_set);
    for (std::size_t i = 0; i < layout.count; ++i) {
        const auto q = static_cast<std::size_t>(layout.quantities[i]);
        if (!valid_range(c.ranges[q])) {
            return static_cast<ConfigField>(static_cast<std::size_t>(ConfigField::kRangeFx) + q);
        }
    }
    if (!std::isfinite(c.bold_theta_per_x)) {
        return ConfigField::kBoldThetaPerX;
    }
    if (c.max_moves_per_branch_point == 0) {
        return ConfigField::kMaxMovesPerBranchPoint;
    }
    return ConfigField::kNone;
}

const char* field_name(ConfigField field) {
    switch (field) {
        case ConfigField::kNone:
            return "none";
        case ConfigField::kIncrementZ:
            return "increment_z";
        case ConfigField::kIncrementX:
            return "increment_x";
        case ConfigField::kIncrementTheta:
            return "increment_theta";
        case ConfigField::kXThetaCoupling:
            return "x_theta_coupling";
        case ConfigField::kForceLimit:
            return "force_limit";
        case ConfigField::kTorqueArm:
            return "torque_arm";
        case ConfigField::kLowerForceLimit:
            return "lower_force_limit";
        case ConfigField::kZFinishPosition:
            return "z_finish_position";
        case ConfigField::kLargestZError:
            return "largest_z_error";
        case ConfigField::kFinishForce:
            return "finish_force";
        case ConfigField::kStateSet:
            return "state_set";
        case ConfigField::kRangeFx:
            return "ranges.fx";
        case ConfigField::kRangeFz:
            return "ranges.fz";
        case ConfigField::kRangeFtheta:
            return "ranges.ftheta";
        case ConfigField::kRangeDFxDz:
            return "ranges.dfx_dz";
        case ConfigField::kRangeDFzDz:
            return "ranges.dfz_dz";
        case ConfigField::kRangeDFthetaDz:
            return "ranges.dftheta_dz";
        case ConfigField::kRangeZ:
            return "ranges.z";
        case ConfigField::kBoldThetaPerX:
            return "bold_theta_per_x";
        case ConfigField::kMaxMovesPerBranchPoint:
            return "max_moves_per_branch_point";
    }
    return "unknown";
}

}  // namespace mitpar::learner

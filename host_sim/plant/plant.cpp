#include "host_sim/plant/plant.hpp"

namespace mitpar::plant {

Plant::Plant(const PlantConfig& config, std::uint64_t seed)
    : config_(config),
      peg_(config.model, derive_seed(seed, 1)),
      sensor_(config.sensor, derive_seed(seed, 2)) {
    for (const AxisParams& p : config_.axes) {
        axes_.emplace_back(p);
    }
    peg_.reset(gripper_from_axes());
}

void Plant::set_hole_error(double theta, double x) {
    hole_theta_ = theta;
    hole_x_ = x;
    peg_.reset(gripper_from_axes());
}

double Plant::hole_tilt() const {
    return axes_[static_cast<int>(hal::Axis::kTilt)].position() + hole_theta_;
}

Pose2 Plant::gripper_from_axes() const {
    const double beta = hole_tilt();
    return gripper_from_axes(beta, Rot2::of(beta));
}

Pose2 Plant::gripper_from_axes(double beta, const Rot2& hole_rot) const {
    // World: X, Z from the axes with the tip start_height above the mouth at zero. The hole
    // frame is the world turned by the table's tilt about the tilt axis, tilt_axis_depth
    // under the mouth centre (at hole_x_).
    const double depth = config_.tilt_axis_depth;
    const Vec2 from_axis{
        axes_[static_cast<int>(hal::Axis::kX)].position() - hole_x_,
        axes_[static_cast<int>(hal::Axis::kZ)].position() + config_.start_height + depth};
    const Vec2 h = hole_rot.inverse(from_axis);
    return {h.x, h.z - depth, -beta};
}

PlantStepStats Plant::step(double dt) {
    for (unsigned i = 0; i < hal::kAxisCount; ++i) {
        axes_[i].step(dt, volts_[i], loads_[i]);
    }
    // One tilt for the whole step: the solve does not move the axes.
    const double beta = hole_tilt();
    const Rot2 hole_rot = hole_rotations_.of(beta);
    PlantStepStats st = step_with_gripper(dt, gripper_from_axes(beta, hole_rot));
    // Reactions for the next step: the peg pushes the gripper with the contact force; the
    // hole takes the opposite force, a moment about the tilt axis.
    const Wrench2 w = peg_.contact_wrench({0.0, -config_.tilt_axis_depth});
    const Vec2 fw = hole_rot.apply({w.fx, w.fz});
    loads_[static_cast<int>(hal::Axis::kX)] = fw.x;
    loads_[static_cast<int>(hal::Axis::kZ)] = fw.z;
    loads_[static_cast<int>(hal::Axis::kTilt)] = -w.my;
    return st;
}

namespace {

// No hole: the peg is solved far above any contact, so it carries no load at all.
Pose2 away_from_hole(const Pose2& gripper) {
    constexpr double kAway = 1000.0;  // in
    return {gripper.x, gripper.z + kAway, gripper.theta};
}

}  // namespace

void Plant::remove_hole() {
    hole_present_ = false;
    // Contacts and their friction anchors go with the hole: nothing is left to spring back.
    peg_.reset(away_from_hole(gripper_from_axes()));
}

PlantStepStats Plant::step_with_gripper(double dt, const Pose2& gripper) {
    const SolveStats s = peg_.solve(hole_present_ ? gripper : away_from_hole(gripper));
    sense(dt);
    time_ += dt;
    return {s.evaluations, s.converged};
}

void Plant::sense(double dt) {
    // The sensor sits on the gripper, sensor_offset up the undeflected peg axis; it reads
    // the force of the peg on the gripper, which in equilibrium is the contact force.
    const Pose2& g = peg_.gripper_pose();
    const Rot2& rg = peg_.gripper_rotation();
    const Vec2 origin = Vec2{g.x, g.z} + rg.apply({0.0, config_.sensor_offset});
    const Wrench2 w = peg_.contact_wrench(origin);
    const Vec2 f = rg.inverse({w.fx, w.fz});
    wrench_ = {f.x, 0.0, f.z, 0.0, w.my, 0.0};
    sensor_.step(dt, wrench_);
}

}  // namespace mitpar::plant

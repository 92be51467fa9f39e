// The learner's force states for the planar peg-in-hole task (thesis Fig. 4.1: Fx, Fz,
// Ft and their derivatives over the Z increment of the move).
//
// F_theta is the "force" on the rotational freedom theta of the planar task (thesis, terminology:
// torques on rotations are called forces): the moment about the axis normal to the X-Z
// plane of the task, i.e. the JR3 My with the sensor's X and Z along the robot's X and
// Z. How the JR3 was mounted on the MITPAR (Fig. 3.1) is not given, so the component and
// its sign are configuration. Moments are about the sensor origin; no transfer to the
// peg tip is applied (the thesis does not say it did one).
#pragma once

#include "firmware/force_io/wrench.hpp"

namespace mitpar::firmware::force_io {

struct TaskAxes {
    WrenchComponent x = WrenchComponent::kFx;
    WrenchComponent z = WrenchComponent::kFz;
    WrenchComponent theta = WrenchComponent::kMy;
    float x_sign = 1.0F;
    float z_sign = 1.0F;
    float theta_sign = 1.0F;
};

struct TaskForces {
    float fx = 0.0F;      // lb
    float fz = 0.0F;      // lb
    float ftheta = 0.0F;  // in·lb
};

TaskForces task_forces(const Wrench& wrench, const TaskAxes& axes);

struct ForceDerivatives {
    bool valid = false;       // false: no earlier settled forces, or |dz| too small
    float dfx_dz = 0.0F;      // lb/in
    float dfz_dz = 0.0F;      // lb/in
    float dftheta_dz = 0.0F;  // in·lb/in
};

// dF/dZ between consecutive settled moves. Every settled result becomes the next
// baseline, so a corrective X or theta move (dz = 0, no derivative) still moves the
// baseline to where the next Z increment starts.
class DerivativeTracker {
  public:
    // min_dz_in: smaller |dz| gives no derivative (the thesis' minimum reliable move is
    // 0.002 in).
    explicit DerivativeTracker(float min_dz_in = 0.001F) : min_dz_in_(min_dz_in) {}

    void reset() { have_baseline_ = false; }
    ForceDerivatives update(const TaskForces& settled, float dz_in);

  private:
    float min_dz_in_;
    bool have_baseline_ = false;
    TaskForces baseline_{};
};

}  // namespace mitpar::firmware::force_io

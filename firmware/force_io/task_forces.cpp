#include "firmware/force_io/task_forces.hpp"

#include <cmath>

namespace mitpar::firmware::force_io {

TaskForces task_forces(const Wrench& wrench, const TaskAxes& axes) {
    return TaskForces{axes.x_sign * wrench[index(axes.x)], axes.z_sign * wrench[index(axes.z)],
                      axes.theta_sign * wrench[index(axes.theta)]};
}

ForceDerivatives DerivativeTracker::update(const TaskForces& settled, float dz_in) {
    ForceDerivatives out{};
    if (have_baseline_ && std::fabs(dz_in) >= min_dz_in_) {
        out.valid = true;
        out.dfx_dz = (settled.fx - baseline_.fx) / dz_in;
        out.dfz_dz = (settled.fz - baseline_.fz) / dz_in;
        out.dftheta_dz = (settled.ftheta - baseline_.ftheta) / dz_in;
    }
    baseline_ = settled;
    have_baseline_ = true;
    return out;
}

}  // namespace mitpar::firmware::force_io

#include "firmware/learner/probe_driver.hpp"

#include <cmath>

namespace mitpar::firmware::learner {

namespace lrn = mitpar::learner;

namespace {

bool finite(const lrn::Measurement& m) {
    return std::isfinite(m.fx) && std::isfinite(m.fz) && std::isfinite(m.ftheta) &&
           std::isfinite(m.x) && std::isfinite(m.z) && std::isfinite(m.theta);
}

}  // namespace

ProbeStep ProbeDriver::step(const lrn::Measurement& m) {
    ProbeStep out;
    if (!finite(m)) {
        out.outcome = protocol::ProbeOutcome::kAborted;
        out.reason = protocol::AssemblyReason::kInvalidMeasurement;
        return out;
    }
    values_.step = steps_;
    values_.x_in = static_cast<float>(m.x);
    values_.z_in = static_cast<float>(m.z);
    values_.theta_rad = static_cast<float>(m.theta);
    values_.fx = static_cast<float>(m.fx);
    values_.fz = static_cast<float>(m.fz);
    values_.ftheta = static_cast<float>(m.ftheta);
    if (started_) {
        // As MoveDriver's branch point: the measured ΔZ, the commanded one if it is nil.
        double dz = m.z - previous_.z;
        if (std::fabs(dz) < 1e-9) {
            dz = -config_.increment_z;
        }
        values_.dfx_dz = static_cast<float>((m.fx - previous_.fx) / dz);
        values_.dfz_dz = static_cast<float>((m.fz - previous_.fz) / dz);
        values_.dftheta_dz = static_cast<float>((m.ftheta - previous_.ftheta) / dz);
    } else {
        started_ = true;
        origin_ = {m.x, m.z, m.theta};
    }
    previous_ = m;
    if (lrn::force_magnitude(m.fx, m.fz, m.ftheta, config_.torque_arm) >= config_.force_limit) {
        out.outcome = protocol::ProbeOutcome::kReachedLimit;
        return out;
    }
    if (static_cast<double>(steps_ + 1) * config_.increment_z > travel_) {
        out.outcome = protocol::ProbeOutcome::kGaveUp;
        return out;
    }
    ++steps_;
    out.next = {origin_.x, origin_.z - steps_ * config_.increment_z, origin_.theta};
    return out;
}

}  // namespace mitpar::firmware::learner

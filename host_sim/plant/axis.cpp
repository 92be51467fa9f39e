#include "host_sim/plant/axis.hpp"

#include <algorithm>
#include <cmath>

#include "host_sim/plant/units.hpp"

namespace mitpar::plant {

void Axis::step(double dt, double volts, double external_load) {
    const double v = std::clamp(volts, -p_.dac_limit, p_.dac_limit);
    const double current = std::clamp(p_.amplifier_gain * v, -p_.current_limit, p_.current_limit);
    const double drive = p_.torque_constant * current + external_load * p_.output_per_motor_rad;
    double w = motor_speed_;
    if (w == 0.0) {
        if (std::fabs(drive) <= p_.stiction) {
            return;  // held by stiction: no creep
        }
    }
    // Semi-implicit Euler, viscous term implicit. The Coulomb torque opposes the motion, or
    // the drive when breaking away from rest.
    const double dir = w != 0.0 ? (w > 0.0 ? 1.0 : -1.0) : (drive > 0.0 ? 1.0 : -1.0);
    double next =
        (w + dt * (drive - dir * p_.coulomb) / p_.inertia) / (1.0 + dt * p_.viscous / p_.inertia);
    if (next * dir < 0.0) {
        // Friction brought the axis to rest within the step: stop there unless the drive
        // breaks it away again.
        next = std::fabs(drive) <= p_.stiction ? 0.0 : next;
    }
    motor_angle_ += 0.5 * dt * (w + next);
    motor_speed_ = next;
}

std::int32_t Axis::encoder_counts() const {
    const double counts = std::floor(motor_angle_ / (2.0 * kPi) * p_.counts_per_motor_rev);
    // The Whedco counters are 32 bits and wrap.
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(static_cast<std::int64_t>(counts)));
}

void Axis::set_position(double output) {
    motor_angle_ = output / p_.output_per_motor_rad;
    motor_speed_ = 0.0;
}

}  // namespace mitpar::plant

// A tiny axis for the servo tests: a mass with viscous friction, force proportional to
// the amplifier's input volts (a current-mode amplifier), read back as encoder counts.
#pragma once

#include <cmath>
#include <cstdint>

namespace mitpar::firmware::servo::testing {

class AxisPlant {
  public:
    AxisPlant(float accel_per_volt, float viscous_per_s, float counts_per_unit)
        : accel_per_volt_(accel_per_volt),
          viscous_per_s_(viscous_per_s),
          counts_per_unit_(counts_per_unit) {}

    // Integrates dt seconds at constant drive (semi-implicit Euler, small substeps).
    void step(float volts, double dt) {
        constexpr int kSubsteps = 20;
        const double h = dt / kSubsteps;
        for (int i = 0; i < kSubsteps; ++i) {
            velocity_ += h * (accel_per_volt_ * volts - viscous_per_s_ * velocity_);
            position_ += h * velocity_;
        }
    }

    double position() const { return position_; }
    std::int32_t counts() const {
        return static_cast<std::int32_t>(std::floor(position_ * counts_per_unit_));
    }

  private:
    double accel_per_volt_;
    double viscous_per_s_;
    double counts_per_unit_;
    double position_ = 0.0;
    double velocity_ = 0.0;
};

}  // namespace mitpar::firmware::servo::testing

#pragma once
// One robot axis as the servo image sees it: a DAC voltage into a current amplifier, a motor
// with inertia, viscous and Coulomb friction and stiction (the preloaded cam followers and
// bearings, thesis §3.1.4 and App. A.3: "erratic levels of coulomb friction"), a transmission,
// and an incremental encoder on the motor. Stiction is the Karnopp model: a stopped axis stays
// stopped while the net drive torque is below the breakaway torque. Because the axis carries
// momentum, a PD loop can carry it past the set point before friction stops it — the overshoot
// the thesis' own simulation missed (App. C.4).

#include <cstdint>
#include <string>

namespace mitpar::plant {

struct AxisParams {
    std::string name;
    double inertia = 0.005;             // lb·in·s² at the motor, load included
    double viscous = 0.005;             // in·lb·s/rad at the motor
    double coulomb = 1.0;               // in·lb at the motor, while sliding
    double stiction = 1.5;              // in·lb at the motor, breakaway
    double torque_constant = 3.0;       // in·lb/A
    double amplifier_gain = 1.0;        // A/V (transconductance)
    double current_limit = 10.0;        // A
    double dac_limit = 10.0;            // V, DT1406 ±10 V
    double output_per_motor_rad = 1.0;  // in or rad of the axis per motor radian
    double counts_per_motor_rev = 4000.0;
};

class Axis {
  public:
    explicit Axis(const AxisParams& params) : p_(params) {}

    // Advances by dt with `volts` at the amplifier input and an external generalised force on
    // the axis output (lb or in·lb, positive along the axis).
    void step(double dt, double volts, double external_load);

    double position() const { return motor_angle_ * p_.output_per_motor_rad; }  // in or rad
    double velocity() const { return motor_speed_ * p_.output_per_motor_rad; }
    bool stuck() const { return motor_speed_ == 0.0; }
    std::int32_t encoder_counts() const;
    void set_position(double output);  // at rest
    const AxisParams& params() const { return p_; }

  private:
    AxisParams p_;
    double motor_angle_ = 0.0;
    double motor_speed_ = 0.0;
};

}  // namespace mitpar::plant

#pragma once
// The plant: six axes driven by DAC voltages and read by encoders, the gripper pose they give,
// the peg held through its compliance against the hole on the tilt table, and the JR3 on the
// gripper. Steps at a fixed dt chosen by the caller (the servo tick or a sub-step);
// deterministic from one seed.
//
// Planar model (App. C): contact lives in the X-Z plane. X and Z move the gripper; Tilt turns
// the table carrying the hole about an axis tilt_axis_depth under the centre of its mouth
// (plant_config.hpp); Y, Spin and Pan are driven and encoded but move nothing in that plane.
// Contact loads act back on X, Z and Tilt.

#include <array>
#include <cstdint>
#include <vector>

#include "host_sim/plant/axis.hpp"
#include "host_sim/plant/jr3_sensor.hpp"
#include "host_sim/plant/peg_equilibrium.hpp"
#include "host_sim/plant/plant_config.hpp"

namespace mitpar::plant {

struct PlantStepStats {
    int contact_evaluations = 0;
    bool converged = true;
};

class Plant {
  public:
    Plant(const PlantConfig& config, std::uint64_t seed);

    // Hole placement errors (initial_errors.hpp): a tilt of the table and an X offset.
    void set_hole_error(double theta, double x);
    // Between assemblies (the host's part change): the finished hole is taken away, so the
    // peg hangs free wherever the robot left it, until a new hole with its own errors is
    // presented under it.
    void remove_hole();
    void present_hole(double theta, double x) {
        hole_present_ = true;
        set_hole_error(theta, x);
    }
    bool hole_present() const { return hole_present_; }
    // World X of the mouth centre past the hole's X offset, with the table at `tilt` in all
    // (its Tilt axis plus the hole's error): the mouth swings round the tilt axis.
    double mouth_shift(double tilt) const {
        return Rot2::of(tilt).apply({0.0, config_.tilt_axis_depth}).x;
    }

    // Closed-loop use: DAC volts in, one step, encoder counts out.
    void set_dac_volts(hal::Axis axis, double volts) { volts_[static_cast<int>(axis)] = volts; }
    PlantStepStats step(double dt);
    std::int32_t encoder_counts(hal::Axis axis) const {
        return axes_[static_cast<int>(axis)].encoder_counts();
    }
    Axis& axis(hal::Axis a) { return axes_[static_cast<int>(a)]; }

    // Open-loop use (the probe before the servo image exists): the gripper pose in the hole
    // frame is commanded directly; the axes are not stepped.
    PlantStepStats step_with_gripper(double dt, const Pose2& gripper_in_hole);

    // Gripper pose (the undeflected peg tip) in the hole frame, from the axes.
    Pose2 gripper_from_axes() const;
    ContactMode contact_mode() const { return peg_.mode(); }
    const PegEquilibrium& peg() const { return peg_; }
    Wrench6 true_sensor_wrench() const { return wrench_; }
    // The JR3 scan of the last step as the force/IO image receives it (jr3_stream.hpp), and
    // the raw counts it carries.
    const Jr3Words& jr3_words() const { return sensor_.words(); }
    const firmware::force_io::RawCounts& jr3_counts() const { return sensor_.counts(); }
    double time() const { return time_; }
    const PlantConfig& config() const { return config_; }

  private:
    double hole_tilt() const;  // beta: the table's Tilt axis plus the hole's error
    // From the tilt and its rotation (hole_rot = Rot2::of(beta)).
    Pose2 gripper_from_axes(double beta, const Rot2& hole_rot) const;
    void sense(double dt);

    PlantConfig config_;
    std::vector<Axis> axes_;
    std::array<double, hal::kAxisCount> volts_{};
    PegEquilibrium peg_;
    Jr3Sensor sensor_;
    double hole_theta_ = 0.0;
    double hole_x_ = 0.0;
    bool hole_present_ = true;
    RotationMemo hole_rotations_;  // of the table's tilt, each step
    Wrench6 wrench_{};
    std::array<double, hal::kAxisCount> loads_{};
    double time_ = 0.0;
};

}  // namespace mitpar::plant

#pragma once
// The peg held through a compliance, solved for quasi-static equilibrium each step.
//
// Why quasi-static and not a stiff damped model: the peg's mass is a fraction of a pound and
// its contacts are penalty springs of 10^4..10^5 lb/in, so a dynamic peg would ring at several
// kHz and need microsecond sub-steps — hundreds per 1 ms servo tick. The thesis' analysis
// (and Whitney's, which the validation tests use) is quasi-static, and the measurements of
// §4.1 are taken after the forces settle. So each step solves F_spring(q) + F_contact(q) = 0
// for the peg pose q by Newton's method (3 unknowns, typically 1-4 contact evaluations,
// warm-started from the last step), with the friction anchors of the previous step held fixed
// — the path dependence of stick and slip comes from stepping, not from inertia. The robot's
// own dynamics (its axes) stay dynamic in axis.hpp.
//
// The compliance (thesis §6 numbers: 600 lb/in and 300 in·lb/deg at the peg, or the Test7
// wrist) acts at the centre of compliance, a point on the peg axis `centre` above the tip,
// with stiffnesses along the gripper's axes.

#include <array>

#include "host_sim/plant/friction.hpp"
#include "host_sim/plant/geometry.hpp"
#include "host_sim/plant/rng.hpp"

namespace mitpar::plant {

struct Compliance {
    double kx = 600.0;                 // lb/in, across the peg
    double kz = 2000.0;                // lb/in, along the peg (App. A.4 structural stiffness)
    double ktheta = 300.0 * 57.29578;  // in·lb/rad (300 in·lb/deg)
    double centre = 3.45;              // in above the peg tip
};

struct ContactStiffness {
    double normal = 2.0e4;      // lb/in, penetration × this = normal force (App. C.1)
    double tangential = 2.0e4;  // lb/in, the stick spring of friction.hpp
};

struct Wrench2 {
    double fx = 0.0;
    double fz = 0.0;
    double my = 0.0;  // about +Y, at the point stated by whoever returns it
};

struct SolveStats {
    int evaluations = 0;  // contact evaluations used (the benchmark's cost unit)
    int iterations = 0;
    bool converged = true;
};

struct PegModel {
    PegGeometry peg;
    HoleGeometry hole;
    Compliance compliance;
    ContactStiffness stiffness;
    FrictionParams friction;
};

class PegEquilibrium {
  public:
    PegEquilibrium(const PegModel& model, std::uint64_t seed);

    // Places the peg at its undeflected pose under `gripper` and forgets all contacts.
    void reset(const Pose2& gripper);
    // Moves the gripper (the undeflected pose of the peg tip, hole frame) and solves.
    SolveStats solve(const Pose2& gripper);

    const Pose2& peg_pose() const { return peg_; }
    const Pose2& gripper_pose() const { return gripper_; }
    const Rot2& gripper_rotation() const { return gripper_rotations_.last(); }  // of its theta
    const ContactSet& contacts() const { return contacts_; }
    ContactMode mode() const { return classify(contacts_); }
    // Total force of the hole on the peg, hole frame, moment about `point` (hole frame).
    Wrench2 contact_wrench(Vec2 point) const;
    // Force and moment on the peg of contact i (tangential + normal), hole frame.
    Vec2 contact_force(int i) const { return force_[i]; }
    const FrictionState& friction_state(int i) const { return friction_[i]; }
    const PegModel& model() const { return model_; }
    // Changes the holding compliance (a wrist swap, or letting go of the peg) keeping contacts.
    void set_compliance(const Compliance& compliance) { model_.compliance = compliance; }

  private:
    struct Residual {
        double q[3];
        double k[3][3];  // -dQ/dq (positive definite in the stuck, linear case)
        double norm2;
    };
    // The gripper's pose and, with it, gripper_rotation().
    void set_gripper(const Pose2& gripper) {
        gripper_ = gripper;
        gripper_rotations_.of(gripper.theta);
    }
    void evaluate(const Pose2& q, Residual& out, std::array<FrictionForce, kMaxCandidates>& ff);
    // Newton from q (r, ff evaluated there) towards r = 0; true when it got there.
    bool newton(Pose2& q, Residual& r, std::array<FrictionForce, kMaxCandidates>& ff,
                SolveStats& stats);
    void commit(const std::array<FrictionForce, kMaxCandidates>& ff);

    PegModel model_;
    Vec2 chamfer_n_;  // chamfer_normal(model_.hole), for every evaluation
    Rng rng_;
    Pose2 gripper_;
    RotationMemo gripper_rotations_;  // last() is gripper_.theta's: every evaluation uses it
    RotationMemo peg_rotations_;      // an evaluation's: the first of a step is mostly at rest
    Pose2 peg_;
    ContactSet contacts_;
    std::array<FrictionState, kMaxCandidates> friction_{};
    std::array<Vec2, kMaxCandidates> force_{};
    std::array<bool, kMaxCandidates> force_slip_{};
    int evaluations_ = 0;
};

}  // namespace mitpar::plant

// Thesis §2.2: "During one point contact, the values of dFx/dZ and dFθ/dZ will have
// the same sign. At the onset of two point contact, the value of dFθ/dZ will reverse in sign,
// because the contact forces are now reducing the misalignment of the peg rather than
// increasing it."
//
// The contact type that statement describes is the assembly's own (Figure 2.4): the peg tilted
// by θ0, the hole not, the peg moved along the hole axis (the NAP). The hole's mouth corner
// meets the peg's side first, h above the tip and below the sensor and centre of compliance
// (both L = 3.45 in above the tip in the coke-can preset): M_S = (L - h)·F2 turns the peg
// further from the hole axis, and since the sensor sits at the centre of compliance,
// Fθ = Kθ·(θ - θ0) grows with every step. When the tip corner reaches the opposite wall the
// pair of contacts is a couple that turns the peg back (going deeper, the hole allows less
// tilt): Fθ falls, so dFθ/dZ reverses while dFx/dZ keeps its sign; Fθ itself changes sign a
// few steps later, once the peg has turned back past θ0 (M_S -> -h·F).
//
// Sign convention: the plant's Fθ is the moment about +Y with the sensor's Z up the peg, the
// convention in which the thesis' own Figure 4.1 reads Ft/Fx = -3.44 in. In it a side force
// below the sensor gives Fx and Fθ of opposite signs, so during this one-point phase dFx/dZ and
// dFθ/dZ have OPPOSITE signs (as in Figure 4.1: dFx/dZ > 0, dFt/dZ < 0); "the same sign" holds
// only for Fθ taken about -Y. What does not depend on the convention is the relation between
// the two derivatives flipping at the onset, which is what these tests assert.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "host_sim/plant/jr3_reader.hpp"
#include "host_sim/plant/plant.hpp"
#include "host_sim/plant/presets.hpp"
#include "host_sim/plant/units.hpp"

namespace mitpar::plant {
namespace {

struct Step {
    ContactMode mode = ContactMode::kNone;
    bool mouth_corner_only = false;  // every active contact is a hole corner on the peg's side
    double dfx = 0.0;                // per inch of Z, Z up positive (dZ < 0 going in)
    double dft = 0.0;
};

// What is tilted: the peg, moved along the hole axis (Figure 2.4, the assembly's contact), or
// the hole with its mouth under the peg, the peg moved along its own axis (the §4.1 probe's).
enum class Tilted { kPeg, kHole };

// The probe's increments (0.025 in in 10 solves, 50 ms to settle), read through the JR3 path
// (the firmware's stream decoder and decoupling) after a tare, the gripper commanded directly
// (no servo). Full scale 500 so the sensor's rating does not clip the two-point forces and the
// counts (0.03 lb) do not quantise the derivatives; mu_s = mu_k so stick-slip does not chatter.
std::vector<Step> approach(double tilt_deg, Tilted tilted = Tilted::kPeg) {
    PlantConfig c = preset("coke_can");
    c.sensor.full_scale = {500, 500, 500, 500, 500, 500};
    c.model.friction.mu_static = c.model.friction.mu_kinetic;
    Plant plant(c, 5);
    Jr3Reader jr3(c.sensor);
    const double tilt = deg_to_rad(tilt_deg);
    const bool hole = tilted == Tilted::kHole;
    if (hole) {
        plant.set_hole_error(tilt, -plant.mouth_shift(tilt));
    }
    // The tilted hole: axis Z, the tip start_height above the mouth at 0; the tilted peg: the
    // gripper in the hole frame.
    Pose2 gripper{0.0, hole ? 0.0 : c.start_height, tilt};
    const auto solve = [&] {
        if (hole) {
            plant.axis(hal::Axis::kZ).set_position(gripper.z);
            plant.step_with_gripper(1e-3, plant.gripper_from_axes());
        } else {
            plant.step_with_gripper(1e-3, gripper);
        }
        jr3.read(plant.jr3_words());
    };
    constexpr int kSettle = 50;
    Wrench6 mean{};
    for (int i = 0; i < kSettle; ++i) {
        solve();
        for (int ch = 0; ch < kJr3Channels; ++ch) {
            mean[ch] += jr3.untared()[ch] / kSettle;
        }
    }
    jr3.tare(mean);
    constexpr double kIncrement = 0.025;
    std::vector<Step> steps;
    Wrench6 last = jr3.wrench();
    while (plant.contact_mode() != ContactMode::kBottom && steps.size() < 200) {
        const double from = gripper.z;
        for (int k = 1; k <= 10; ++k) {
            gripper.z = from - kIncrement * k / 10;
            solve();
        }
        for (int i = 0; i < kSettle; ++i) {
            solve();
        }
        const Wrench6 now = jr3.wrench();
        Step s;
        s.mode = plant.contact_mode();
        s.mouth_corner_only = s.mode != ContactMode::kNone;
        const ContactSet& cs = plant.peg().contacts();
        for (int i = 0; i < cs.count; ++i) {
            s.mouth_corner_only =
                s.mouth_corner_only && (!cs.c[i].active || cs.c[i].surface == Surface::kPegSide);
        }
        s.dfx = (now[0] - last[0]) / -kIncrement;
        s.dft = (now[4] - last[4]) / -kIncrement;
        last = now;
        steps.push_back(s);
    }
    return steps;
}

struct Mean {
    double dfx = 0.0;
    double dft = 0.0;
};

// Mean derivatives of steps [from, from + n), which must all be in `mode`.
Mean mean_of(const std::vector<Step>& steps, size_t from, size_t n, ContactMode mode) {
    Mean m;
    for (size_t k = from; k < from + n; ++k) {
        EXPECT_EQ(steps[k].mode, mode) << "step " << k;
        m.dfx += steps[k].dfx / n;
        m.dft += steps[k].dft / n;
    }
    return m;
}

size_t first_step_in(const std::vector<Step>& steps, ContactMode mode) {
    size_t i = 0;
    while (i < steps.size() && steps[i].mode != mode) {
        ++i;
    }
    return i;
}

constexpr size_t kAveraged = 4;

struct Phases {
    Mean first_one_point;  // the first steps of one-point contact
    Mean before_onset;     // the last one-point steps
    Mean after_onset;      // two-point steps, skipping the step that straddles the onset
};

Phases phases(double tilt_deg, Tilted tilted = Tilted::kPeg) {
    const std::vector<Step> steps = approach(tilt_deg, tilted);
    const size_t contact = first_step_in(steps, ContactMode::kOnePoint);
    const size_t onset = first_step_in(steps, ContactMode::kTwoPoint);
    Phases p;
    if (onset + 1 + kAveraged > steps.size() || onset < contact + 2 * kAveraged) {
        ADD_FAILURE() << "no two-point contact within the stroke at " << tilt_deg << " deg";
        return p;
    }
    if (tilted == Tilted::kPeg) {
        EXPECT_TRUE(steps[contact].mouth_corner_only)
            << "the first contact is not the mouth corner";
    }
    p.first_one_point = mean_of(steps, contact + 1, kAveraged, ContactMode::kOnePoint);
    p.before_onset = mean_of(steps, onset - kAveraged, kAveraged, ContactMode::kOnePoint);
    p.after_onset = mean_of(steps, onset + 1, kAveraged, ContactMode::kTwoPoint);
    return p;
}

TEST(TwoPointOnset, MouthCornerFirstReversesDFthetaDZ) {
    for (const double tilt : {3.0, 4.0}) {
        SCOPED_TRACE(tilt);
        const Phases p = phases(tilt);
        const Mean& b = p.before_onset;
        const Mean& a = p.after_onset;
        ASSERT_NE(b.dft, 0.0);
        // The reversal: dFθ/dZ changes sign, dFx/dZ does not.
        EXPECT_LT(b.dft * a.dft, 0.0) << "dFt/dZ before " << b.dft << ", after " << a.dft;
        EXPECT_GT(b.dfx * a.dfx, 0.0) << "dFx/dZ before " << b.dfx << ", after " << a.dfx;
        // One-point, in the plant's (Figure 4.1) convention: opposite signs, see the top.
        EXPECT_LT(b.dfx * b.dft, 0.0) << "dFx/dZ " << b.dfx << ", dFt/dZ " << b.dft;
        EXPECT_LT(p.first_one_point.dfx * p.first_one_point.dft, 0.0);
        // The couple is stiffer than the single contact.
        EXPECT_GT(std::abs(a.dft), 2.0 * std::abs(b.dft));
    }
}

// At 2° the one-point phase is long: the mouth corner climbs the peg past h = (L + h0)/2
// (h0 where it first touched), where d[(L - h)·F2] = 0; above it the single contact already
// turns the peg back, so dFθ/dZ reverses inside the one-point phase and not at the onset —
// the thesis' reason for the reversal, "reducing the misalignment rather than increasing it",
// holds, its timing does not.
TEST(TwoPointOnset, HighMouthContactReversesBeforeTheOnset) {
    const Phases p = phases(2.0);
    EXPECT_LT(p.first_one_point.dfx * p.first_one_point.dft, 0.0);
    EXPECT_LT(p.first_one_point.dft * p.before_onset.dft, 0.0)
        << "first " << p.first_one_point.dft << ", before onset " << p.before_onset.dft;
    EXPECT_GT(p.before_onset.dft * p.after_onset.dft, 0.0);
}

// The §4.1 probe's contact (the hole tilted, the peg moved along its own axis), where two-point
// contact starts within the stroke at 3° (at 1° and 1.5° the force limit, and the hole's
// bottom, come long before). One-point: the tip slides down the inclined wall, dFx/dZ =
// K tan(theta) > 0. Two-point: the peg is trapped laterally, so dFx/dZ collapses ("no longer a
// valid source of angular misalignment information", §2.2) while the moment builds much faster.
//
// Why dFθ/dZ does not reverse here, unlike the peg-tilted contact above: the first contact is
// a tip corner on the wall, F1 at L = 3.45 in below the sensor (at the centre of compliance):
// M_S = -L·F1 turns the peg toward the hole's axis, i.e. this single contact already reduces
// the misalignment. The second contact, the mouth corner on the opposite side, F2 at h above
// the tip, makes M_S = -L·F1 + (L - h)·F2, a couple -h·F once F1 ~ F2: going deeper the hole
// allows less tilt, so it turns the peg further the same way and Fθ = Kθ·(θ - θ_gripper) keeps
// its sign and grows. The reversal needs a first contact that increases the misalignment: the
// mouth corner on the side of a tilted peg, M_S = (L - h)·F2.
TEST(TwoPointOnset, TiltedHoleTrapsThePegLaterally) {
    const Phases p = phases(3.0, Tilted::kHole);
    const Mean& b = p.before_onset;
    const Mean& a = p.after_onset;
    EXPECT_GT(b.dfx, 10.0);
    EXPECT_LT(std::fabs(a.dfx), 0.5 * b.dfx);
    EXPECT_GT(std::fabs(a.dft), 2.0 * std::fabs(b.dft));
    EXPECT_GT(b.dft * a.dft, 0.0) << "dFt/dZ before " << b.dft << ", after " << a.dft;
}

}  // namespace
}  // namespace mitpar::plant

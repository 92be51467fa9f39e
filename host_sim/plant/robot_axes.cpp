#include "host_sim/plant/robot_axes.hpp"

#include "host_sim/plant/units.hpp"

namespace mitpar::plant {
namespace {

// Reflected inertia of a translating weight (lb) through `out_per_rad` in/rad.
double reflected(double weight_lb, double out_per_rad) {
    return weight_lb / kGravity * out_per_rad * out_per_rad;
}

}  // namespace

std::array<AxisParams, hal::kAxisCount> mitpar_axes() {
    // Estimates (not in the thesis): Aerotech 1410 rotor 0.0015 lb·in·s², 3 in·lb/A; the
    // current limits give X, Y about 2 g and Z about 3 g (App. A.4). Inland torque motors
    // rotor 0.003 lb·in·s²; Coulomb friction of a few pounds at the cam followers, stiction
    // 1.5 x Coulomb.
    const double screw = 1.0 / (2.0 * kPi);  // 1 in lead
    const double pinion = 0.5;               // 1 in pitch diameter
    std::array<AxisParams, hal::kAxisCount> a{};
    a[0] = {hal::name_of(hal::Axis::kX),
            0.0015 + reflected(60.0, screw),
            0.005,
            8.0 * screw,
            12.0 * screw,
            3.0,
            1.0,
            7.0,
            10.0,
            screw,
            4000.0};
    a[1] = {hal::name_of(hal::Axis::kY),
            0.0015 + reflected(100.0, screw),
            0.005,
            10.0 * screw,
            15.0 * screw,
            3.0,
            1.0,
            7.0,
            10.0,
            screw,
            4000.0};
    a[2] = {hal::name_of(hal::Axis::kZ),
            0.0015 + reflected(30.0, pinion),
            0.005,
            6.0 * pinion,
            9.0 * pinion,
            3.0,
            1.0,
            15.0,
            10.0,
            pinion,
            4000.0};
    a[3] = {
        hal::name_of(hal::Axis::kSpin), 0.010, 0.01, 1.0, 1.5, 6.0, 1.0, 10.0, 10.0, 1.0, 4000.0};
    a[4] = {hal::name_of(hal::Axis::kPan),
            0.003 + 0.5 / 100.0,
            0.005,
            1.0,
            1.5,
            7.2,
            1.0,
            10.0,
            10.0,
            1.0 / 10.0,
            4000.0};
    // Tilt: the table holds the hole still under the §4.1 probe's contact, as Figure 4.1's
    // 1.5° derivatives say it did (they scatter by 0.23 lb/in; a table that gives a count in
    // the last increment takes a fifth to two fifths off that increment's dF/dZ). The
    // contact's moment about the table's axis at the force limit grows with the tilt, to
    // between 3 and 4.5 in·lb at 5°: 0.3 in·lb of stiction at the motor is 4.5 in·lb at the
    // table. Its dead band, 0.0008 rad under the thesis's 0.5 in·lb/count, is still under
    // the 0.001 rad Θ step (§2.4.2: "much finer moves in Θ than in X"), which breaks it away.
    a[5] = {hal::name_of(hal::Axis::kTilt),
            0.003 + 0.3 / 225.0,
            0.005,
            0.2,
            0.3,
            7.2,
            1.0,
            10.0,
            10.0,
            1.0 / 15.0,
            4000.0};
    return a;
}

}  // namespace mitpar::plant

// Axes: transmissions, encoders, stiction without creep, and PD settling on both sides of the
// set point with friction (the overshoot App. C.4 says the thesis' simulation missed).
#include "host_sim/plant/axis.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/plant/robot_axes.hpp"
#include "host_sim/plant/units.hpp"

namespace mitpar::plant {
namespace {

TEST(Axis, TransmissionsAndEncoders) {
    const auto axes = mitpar_axes();
    Axis x(axes[0]);
    x.set_position(1.0);  // 1 in = one screw turn
    EXPECT_EQ(x.encoder_counts(), 4000);
    Axis z(axes[2]);
    z.set_position(kPi * 1.0);  // one pinion turn: pi x pitch diameter
    EXPECT_EQ(z.encoder_counts(), 4000);
    Axis tilt(axes[5]);
    tilt.set_position(2.0 * kPi);
    EXPECT_EQ(tilt.encoder_counts(), 60000);  // thesis §4.1
    Axis pan(axes[4]);
    pan.set_position(2.0 * kPi);
    EXPECT_EQ(pan.encoder_counts(), 40000);
}

TEST(Axis, StictionHoldsBelowBreakaway) {
    AxisParams p = mitpar_axes()[0];
    Axis a(p);
    const double volts_below = 0.9 * p.stiction / p.torque_constant / p.amplifier_gain;
    for (int i = 0; i < 1000; ++i) {
        a.step(1e-3, volts_below, 0.0);
    }
    EXPECT_EQ(a.position(), 0.0);
    for (int i = 0; i < 100; ++i) {
        a.step(1e-3, 2.0 * volts_below, 0.0);
    }
    EXPECT_GT(a.position(), 0.0);
}

// A PD loop like the servo image's, on counts, with 12-bit DAC quantisation.
double settle(AxisParams p, double target, double kp, double kd) {
    Axis a(p);
    double last = 0.0;
    for (int i = 0; i < 3000; ++i) {
        const double counts = a.encoder_counts();
        const double target_counts =
            target / p.output_per_motor_rad / (2.0 * kPi) * p.counts_per_motor_rev;
        double v = kp * (target_counts - counts) - kd * (counts - last) / 1e-3;
        last = counts;
        v = std::nearbyint(v / (20.0 / 4096.0)) * (20.0 / 4096.0);
        a.step(1e-3, v, 0.0);
    }
    EXPECT_TRUE(a.stuck());
    return a.position() - target;
}

TEST(Axis, PdWithFrictionSettlesShortAndBeyond) {
    const AxisParams p = mitpar_axes()[0];
    int short_of = 0;
    int beyond = 0;
    for (double target = 0.01; target < 0.5; target += 0.0173) {
        for (const double kd : {0.00002, 0.0001}) {
            const double err = settle(p, target, 0.01, kd);
            short_of += err < -1e-4 ? 1 : 0;
            beyond += err > 1e-4 ? 1 : 0;
        }
    }
    EXPECT_GT(short_of, 0);
    EXPECT_GT(beyond, 0);
}

}  // namespace
}  // namespace mitpar::plant

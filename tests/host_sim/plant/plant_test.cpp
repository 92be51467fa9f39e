// The assembled plant: axes move the gripper, contact loads the axes, the JR3 reads it.
#include "host_sim/plant/plant.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/plant/jr3_reader.hpp"
#include "host_sim/plant/presets.hpp"

namespace mitpar::plant {
namespace {

Wrench6 tare(Plant& plant, Jr3Reader& jr3, const Pose2* gripper) {
    Wrench6 mean{};
    for (int i = 0; i < 100; ++i) {
        if (gripper != nullptr) {
            plant.step_with_gripper(1e-3, *gripper);
        } else {
            plant.step(1e-3);
        }
        jr3.read(plant.jr3_words());
        const Wrench6 w = jr3.untared();
        for (int c = 0; c < kJr3Channels; ++c) {
            mean[c] += w[c] / 100.0;
        }
    }
    jr3.tare(mean);
    return mean;
}

TEST(Plant, NoContactReadsZeroAfterTare) {
    Plant plant(preset("coke_can"), 11);
    Jr3Reader jr3(plant.config().sensor);
    tare(plant, jr3, nullptr);
    for (int i = 0; i < 300; ++i) {
        plant.step(1e-3);
        ASSERT_EQ(plant.contact_mode(), ContactMode::kNone);
        jr3.read(plant.jr3_words());
        const Wrench6 w = jr3.wrench();
        EXPECT_LT(std::fabs(w[0]), 0.015);
        EXPECT_LT(std::fabs(w[2]), 0.015);
        EXPECT_LT(std::fabs(w[4]), 0.015);
    }
}

TEST(Plant, ContactSeenAtTheSensorWithTheLeverArm) {
    Plant plant(preset("coke_can"), 11);
    plant.set_hole_error(0.0315, -plant.mouth_shift(0.0315));  // 1.8°, the mouth under the peg
    const PlantConfig& c = plant.config();
    // Lower along the NAP until one-point contact loads the peg.
    double z = 0.0;
    Pose2 g = plant.gripper_from_axes();
    while (plant.contact_mode() == ContactMode::kNone && z > -5.0) {
        z -= 0.002;
        plant.axis(hal::Axis::kZ).set_position(z);
        g = plant.gripper_from_axes();
        plant.step_with_gripper(1e-3, g);
    }
    for (int i = 0; i < 20; ++i) {
        plant.axis(hal::Axis::kZ).set_position(z -= 0.002);
        plant.step_with_gripper(1e-3, plant.gripper_from_axes());
    }
    ASSERT_EQ(plant.contact_mode(), ContactMode::kOnePoint);
    const Wrench6 w = plant.true_sensor_wrench();
    // Tip contact 3.45 in below the sensor: My / Fx ~ -sensor_offset (Figure 4.1 ratio).
    EXPECT_NEAR(w[4] / w[0], -c.sensor_offset, 0.25 * c.sensor_offset);
    EXPECT_GT(std::fabs(w[0]), 0.5);
}

// The coke can's table turns about its hole's bottom, 4 in under the mouth: the mouth swings
// aside by depth x sin(angle), the bottom stays under the peg, and the Tilt axis feels the
// contact force through that lever.
TEST(Plant, TableTurnsAboutTheTiltAxisUnderTheMouth) {
    const PlantConfig c = preset("coke_can");
    ASSERT_DOUBLE_EQ(c.tilt_axis_depth, c.model.hole.depth);
    Plant plant(c, 5);
    const double tilt = 0.05;
    plant.set_hole_error(tilt, 0.0);
    EXPECT_NEAR(plant.mouth_shift(tilt), c.tilt_axis_depth * std::sin(tilt), 1e-12);
    // The gripper's tip in the hole frame: at the mouth's height it sits off the mouth centre
    // by the swing (less a second-order cos term); at the bottom, on the axis, it is centred.
    plant.axis(hal::Axis::kZ).set_position(-c.start_height);
    const Pose2 at_mouth = plant.gripper_from_axes();
    EXPECT_NEAR(at_mouth.x, -c.tilt_axis_depth * std::sin(tilt), 1e-3);
    EXPECT_DOUBLE_EQ(at_mouth.theta, -tilt);
    plant.axis(hal::Axis::kZ).set_position(-c.start_height - c.tilt_axis_depth);
    const Pose2 at_axis = plant.gripper_from_axes();
    EXPECT_NEAR(at_axis.x, 0.0, 1e-12);
    EXPECT_NEAR(at_axis.z, -c.tilt_axis_depth, 1e-12);
    // Centring the mouth under the peg (what the probe does) puts the tip over the mouth
    // centre, up to the mouth's second-order drop, depth x (1 - cos): here 0.005 in.
    plant.set_hole_error(tilt, -plant.mouth_shift(tilt));
    plant.axis(hal::Axis::kZ).set_position(-c.start_height);
    EXPECT_NEAR(plant.gripper_from_axes().x, 0.0, 5e-4);
}

TEST(Plant, DacDrivesAxesAndContactLoadsThem) {
    Plant plant(preset("coke_can"), 3);
    plant.set_dac_volts(hal::Axis::kZ, -3.0);
    for (int i = 0; i < 50; ++i) {
        plant.step(1e-3);
    }
    EXPECT_LT(plant.axis(hal::Axis::kZ).position(), -0.01);
    EXPECT_LT(plant.encoder_counts(hal::Axis::kZ), -10);
    plant.set_dac_volts(hal::Axis::kZ, 0.0);
    // Same seed, same run.
    Plant a(preset("coke_can"), 9);
    Plant b(preset("coke_can"), 9);
    for (int i = 0; i < 200; ++i) {
        a.set_dac_volts(hal::Axis::kX, 0.5);
        b.set_dac_volts(hal::Axis::kX, 0.5);
        a.step(1e-3);
        b.step(1e-3);
        ASSERT_EQ(a.jr3_words(), b.jr3_words());
        ASSERT_EQ(a.encoder_counts(hal::Axis::kX), b.encoder_counts(hal::Axis::kX));
    }
}

}  // namespace
}  // namespace mitpar::plant

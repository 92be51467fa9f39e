#include "firmware/force_io/task_forces.hpp"

#include <gtest/gtest.h>

namespace mitpar::firmware::force_io {
namespace {

TEST(TaskForces, ThetaIsMyByDefaultAndTheMappingIsConfigurable) {
    const Wrench w{1.0F, 2.0F, 3.0F, 4.0F, 5.0F, 6.0F};
    const TaskForces standard = task_forces(w, TaskAxes{});
    EXPECT_FLOAT_EQ(standard.fx, 1.0F);
    EXPECT_FLOAT_EQ(standard.fz, 3.0F);
    EXPECT_FLOAT_EQ(standard.ftheta, 5.0F);
    TaskAxes turned{};
    turned.x = WrenchComponent::kFy;
    turned.theta = WrenchComponent::kMx;
    turned.theta_sign = -1.0F;
    const TaskForces mapped = task_forces(w, turned);
    EXPECT_FLOAT_EQ(mapped.fx, 2.0F);
    EXPECT_FLOAT_EQ(mapped.ftheta, -4.0F);
}

TEST(DerivativeTracker, DividesConsecutiveSettledDifferencesByTheZIncrement) {
    DerivativeTracker tracker(0.001F);
    EXPECT_FALSE(tracker.update(TaskForces{-0.2F, 0.0F, 0.7F}, 0.025F).valid);  // no baseline
    const ForceDerivatives d = tracker.update(TaskForces{-0.4F, -0.05F, 1.4F}, 0.025F);
    ASSERT_TRUE(d.valid);
    EXPECT_FLOAT_EQ(d.dfx_dz, -0.2F / 0.025F);
    EXPECT_FLOAT_EQ(d.dfz_dz, -0.05F / 0.025F);
    EXPECT_FLOAT_EQ(d.dftheta_dz, 0.7F / 0.025F);
}

TEST(DerivativeTracker, ACorrectiveMoveGivesNoDerivativeButMovesTheBaseline) {
    DerivativeTracker tracker(0.001F);
    tracker.update(TaskForces{0.0F, 0.0F, 0.0F}, 0.0F);
    EXPECT_FALSE(tracker.update(TaskForces{1.0F, 0.0F, 3.0F}, 0.0F).valid);  // X move
    const ForceDerivatives d = tracker.update(TaskForces{1.5F, 0.0F, 4.0F}, 0.05F);
    ASSERT_TRUE(d.valid);
    EXPECT_FLOAT_EQ(d.dfx_dz, 10.0F);
    EXPECT_FLOAT_EQ(d.dftheta_dz, 20.0F);
}

TEST(DerivativeTracker, ResetForgetsTheBaseline) {
    DerivativeTracker tracker(0.001F);
    tracker.update(TaskForces{}, 0.01F);
    tracker.reset();
    EXPECT_FALSE(tracker.update(TaskForces{1.0F, 1.0F, 1.0F}, 0.01F).valid);
}

}  // namespace
}  // namespace mitpar::firmware::force_io

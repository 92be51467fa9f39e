#include "learner/config.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mitpar::learner {
namespace {

TEST(Config, ThesisDefaultsAreValid) {
    const LearnerConfig c;
    EXPECT_EQ(validate(c), ConfigField::kNone);
    EXPECT_DOUBLE_EQ(c.increment_x, 0.010);
    EXPECT_DOUBLE_EQ(c.increment_theta, 0.001);
    EXPECT_DOUBLE_EQ(c.x_theta_coupling, 4.0);
    EXPECT_EQ(c.ranges[0].levels, 6);
}

TEST(Config, NamesTheFirstBadField) {
    LearnerConfig c;
    c.increment_x = 0.0;
    EXPECT_EQ(validate(c), ConfigField::kIncrementX);
    c = {};
    c.increment_theta = std::nan("");
    EXPECT_EQ(validate(c), ConfigField::kIncrementTheta);
    c = {};
    c.force_limit = -1.0;
    EXPECT_EQ(validate(c), ConfigField::kForceLimit);
    c = {};
    c.finish_force = 0.0;
    EXPECT_EQ(validate(c), ConfigField::kFinishForce);
    c = {};
    c.max_moves_per_branch_point = 0;
    EXPECT_EQ(validate(c), ConfigField::kMaxMovesPerBranchPoint);
    EXPECT_STREQ(field_name(validate(c)), "max_moves_per_branch_point");
}

TEST(Config, HysteresisNeedsALowerLimitBelowTheUpper) {
    LearnerConfig c;
    c.lower_force_limit = 3.0;  // unused while hysteresis is off
    EXPECT_EQ(validate(c), ConfigField::kNone);
    c.hysteresis = true;
    EXPECT_EQ(validate(c), ConfigField::kLowerForceLimit);
    c.lower_force_limit = 0.5;
    EXPECT_EQ(validate(c), ConfigField::kNone);
}

TEST(Config, OnlyTheChosenStatesNeedRanges) {
    LearnerConfig c;
    c.ranges[static_cast<std::size_t>(StateQuantity::kFz)] = {1.0, 1.0, 6};
    EXPECT_EQ(validate(c), ConfigField::kNone);  // Fz is not in the 5-state set
    c.state_set = StateSet::kFull7;
    EXPECT_EQ(validate(c), ConfigField::kRangeFz);
    c = {};
    c.state_set = StateSet::kTest6;
    c.ranges[static_cast<std::size_t>(StateQuantity::kDFthetaDz)].levels = 1;
    EXPECT_EQ(validate(c), ConfigField::kRangeDFthetaDz);
    EXPECT_STREQ(field_name(validate(c)), "ranges.dftheta_dz");
}

}  // namespace
}  // namespace mitpar::learner

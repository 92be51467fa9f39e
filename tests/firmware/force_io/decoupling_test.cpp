#include "firmware/force_io/decoupling.hpp"

#include <gtest/gtest.h>

namespace mitpar::firmware::force_io {
namespace {

TEST(Decoupling, IdentityScalesFullScaleCountsToTheRatedLoads) {
    const Jr3Calibration calibration{};
    const Wrench out = decouple(calibration, RawCounts{16384, -16384, 8192, 16384, -8192, 0});
    EXPECT_FLOAT_EQ(out[index(WrenchComponent::kFx)], 25.0F);
    EXPECT_FLOAT_EQ(out[index(WrenchComponent::kFy)], -25.0F);
    EXPECT_FLOAT_EQ(out[index(WrenchComponent::kFz)], 25.0F);
    EXPECT_FLOAT_EQ(out[index(WrenchComponent::kMx)], 50.0F);
    EXPECT_FLOAT_EQ(out[index(WrenchComponent::kMy)], -25.0F);
    EXPECT_FLOAT_EQ(out[index(WrenchComponent::kMz)], 0.0F);
}

TEST(Decoupling, AppliesTheMatrixRowByColumnBeforeScaling) {
    Jr3Calibration calibration{};
    // Cross-talk: Fx picks up 10 % of raw Fz, Mz is the difference of raw Fx and Fy, and
    // My takes half of raw Mx (an asymmetric matrix catches a transposed product).
    calibration.matrix[index(WrenchComponent::kFx)][2] = 0.1F;
    calibration.matrix[index(WrenchComponent::kMz)] = {1.0F, -1.0F, 0.0F, 0.0F, 0.0F, 0.0F};
    calibration.matrix[index(WrenchComponent::kMy)][3] = 0.5F;
    calibration.full_scale = {20.0F, 20.0F, 40.0F, 80.0F, 80.0F, 80.0F};
    const RawCounts raw{1000, 400, -2000, 600, 800, 50};
    const Wrench out = decouple(calibration, raw);
    const float per_count_fx = 20.0F / 16384.0F;
    const float per_count_m = 80.0F / 16384.0F;
    EXPECT_FLOAT_EQ(out[index(WrenchComponent::kFx)], (1000.0F + 0.1F * -2000.0F) * per_count_fx);
    EXPECT_FLOAT_EQ(out[index(WrenchComponent::kFy)], 400.0F * per_count_fx);
    EXPECT_FLOAT_EQ(out[index(WrenchComponent::kFz)], -2000.0F * 40.0F / 16384.0F);
    EXPECT_FLOAT_EQ(out[index(WrenchComponent::kMx)], 600.0F * per_count_m);
    EXPECT_FLOAT_EQ(out[index(WrenchComponent::kMy)], (800.0F + 0.5F * 600.0F) * per_count_m);
    EXPECT_FLOAT_EQ(out[index(WrenchComponent::kMz)], (1000.0F - 400.0F) * per_count_m);
}

TEST(Decoupling, RejectsANonPositiveFullScale) {
    Jr3Calibration calibration{};
    EXPECT_EQ(validate(calibration), hal::Status::kOk);
    calibration.full_scale[index(WrenchComponent::kMz)] = 0.0F;
    EXPECT_EQ(validate(calibration), hal::Status::kInvalidArgument);
}

}  // namespace
}  // namespace mitpar::firmware::force_io

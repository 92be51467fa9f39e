#include "firmware/force_io/offset_reset.hpp"

#include <gtest/gtest.h>

namespace mitpar::firmware::force_io {
namespace {

TEST(OffsetAverager, AveragesExactlyTheConfiguredNumberOfSamples) {
    OffsetAverager averager;
    EXPECT_EQ(averager.add(Wrench{}), OffsetOutcome::kIdle);
    averager.begin(OffsetResetConfig{4, {1, 1, 1, 1, 1, 1}});
    const float fz[] = {1.0F, 1.2F, 0.8F, 1.4F};
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(averager.add(Wrench{0.5F, 0, fz[i], 0, -2.0F, 0}), OffsetOutcome::kAveraging);
    }
    EXPECT_EQ(averager.add(Wrench{0.5F, 0, fz[3], 0, -2.0F, 0}), OffsetOutcome::kDone);
    EXPECT_FALSE(averager.active());
    EXPECT_FLOAT_EQ(averager.offsets()[index(WrenchComponent::kFx)], 0.5F);
    EXPECT_FLOAT_EQ(averager.offsets()[index(WrenchComponent::kFz)], 1.1F);
    EXPECT_FLOAT_EQ(averager.offsets()[index(WrenchComponent::kMy)], -2.0F);
}

TEST(OffsetAverager, ContactDuringTheResetFailsAndKeepsTheOldOffsets) {
    OffsetAverager averager;
    averager.begin(OffsetResetConfig{2, {0.5F, 0.5F, 0.5F, 0.5F, 0.5F, 0.5F}});
    averager.add(Wrench{0.1F, 0, 0, 0, 0, 0});
    ASSERT_EQ(averager.add(Wrench{0.1F, 0, 0, 0, 0, 0}), OffsetOutcome::kDone);
    averager.begin(OffsetResetConfig{2, {0.5F, 0.5F, 0.5F, 0.5F, 0.5F, 0.5F}});
    averager.add(Wrench{0, 0, 0, 0, 0, 0});
    EXPECT_EQ(averager.add(Wrench{0, 0, 0.6F, 0, 0, 0}), OffsetOutcome::kFailed);
    EXPECT_FLOAT_EQ(averager.offsets()[index(WrenchComponent::kFx)], 0.1F);
    EXPECT_FLOAT_EQ(averager.offsets()[index(WrenchComponent::kFz)], 0.0F);
}

}  // namespace
}  // namespace mitpar::firmware::force_io

#include "firmware/force_io/overload_monitor.hpp"

#include <gtest/gtest.h>

namespace mitpar::firmware::force_io {
namespace {

TEST(CheckOverload, WithinLimitsIsNoAbort) {
    EXPECT_FALSE(check_overload(OverloadConfig{}, RawCounts{}, Wrench{22.5F, -22.5F, 45, 0, 0, 0}));
}

TEST(CheckOverload, AnAxisOverItsLimitAbortsNamingIt) {
    const AbortEvent event =
        check_overload(OverloadConfig{}, RawCounts{}, Wrench{0, 0, -45.1F, 0, 0, 0});
    EXPECT_EQ(event.reason, AbortReason::kOverload);
    EXPECT_EQ(event.component, WrenchComponent::kFz);
    EXPECT_FLOAT_EQ(event.value, -45.1F);
}

TEST(CheckOverload, ASaturatedRawChannelAbortsEvenWhenTheForceLooksSmall) {
    // Coupled channels can saturate while the decoupled sum stays small.
    const AbortEvent event =
        check_overload(OverloadConfig{}, RawCounts{0, 0, 0, -16384, 0, 0}, Wrench{});
    EXPECT_EQ(event.reason, AbortReason::kSaturation);
    EXPECT_EQ(event.component, WrenchComponent::kMx);
    EXPECT_FALSE(check_overload(OverloadConfig{}, RawCounts{16318, 0, 0, 0, 0, 0}, Wrench{}));
}

TEST(LivenessMonitor, ExpiresOnceAfterTheAllowedSilence) {
    LivenessMonitor monitor;
    monitor.configure(100, 5);
    monitor.start(1000);
    EXPECT_FALSE(monitor.expired(1500));
    EXPECT_TRUE(monitor.expired(1501));
    EXPECT_FALSE(monitor.connected());
    EXPECT_FALSE(monitor.expired(9000));
    monitor.frame(9000);
    EXPECT_TRUE(monitor.connected());
}

}  // namespace
}  // namespace mitpar::firmware::force_io

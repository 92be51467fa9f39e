#include "firmware/common/send_failures.hpp"

#include <gtest/gtest.h>

namespace mitpar::firmware {
namespace {

using hal::Status;

TEST(SendFailures, CountsWhatDidNotGo) {
    SendFailures failures;
    EXPECT_TRUE(failures.went(Status::kOk));
    failures.count(Status::kOk);
    EXPECT_EQ(failures.total(), 0u);

    EXPECT_FALSE(failures.went(Status::kNotReady));
    failures.count(Status::kOverflow);
    EXPECT_EQ(failures.total(), 2u);
}

}  // namespace
}  // namespace mitpar::firmware

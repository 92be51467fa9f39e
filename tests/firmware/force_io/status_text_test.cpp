#include "firmware/force_io/status_text.hpp"

#include <gtest/gtest.h>

#include <array>
#include <string>

namespace mitpar::firmware::force_io {
namespace {

ForceIoStatus example() {
    ForceIoStatus status{};
    status.forces = {-0.635F, 0.0F, -0.003F, 0.0F, 2.186F, 0.0F};
    status.offsets = {0.8F, -0.3F, 1.3F, 0.2F, 0.4F, -0.1F};
    status.stream.frames = 7000;
    status.stream.samples = 1000;
    status.stream.sync_losses = 2;
    status.stream.missed_frames = 3;
    status.settle = SettleState::kSettling;
    status.settle_run = 12;
    status.settle_run_needed = 84;
    return status;
}

std::string format(const ForceIoStatus& status) {
    std::array<char, 1024> buffer{};
    std::size_t length = 0;
    EXPECT_EQ(format_status(status, buffer, length), hal::Status::kOk);
    EXPECT_EQ(std::string(buffer.data()).size(), length);
    return std::string(buffer.data(), length);
}

TEST(StatusText, ShowsForcesOffsetsStreamHealthAndSettleState) {
    const std::string text = format(example());
    EXPECT_NE(text.find("JR3 connected"), std::string::npos) << text;
    EXPECT_NE(text.find("forces   Fx   -0.635"), std::string::npos) << text;
    EXPECT_NE(text.find("My   +2.186"), std::string::npos) << text;
    EXPECT_NE(text.find("offsets  Fx   +0.800"), std::string::npos) << text;
    EXPECT_NE(text.find("overload none"), std::string::npos) << text;
    EXPECT_NE(text.find("sync losses 2 missed frames 3"), std::string::npos) << text;
    EXPECT_NE(text.find("settling, run 12 of 84 samples"), std::string::npos) << text;
}

TEST(StatusText, NamesTheAbort) {
    ForceIoStatus status = example();
    status.abort = AbortEvent{AbortReason::kOverload, WrenchComponent::kFz, 46.25F};
    EXPECT_NE(format(status).find("overload ABORT: Fz +46.250 over its limit"), std::string::npos);
    status.abort = AbortEvent{AbortReason::kSaturation, WrenchComponent::kMx, -16384.0F};
    EXPECT_NE(format(status).find("Mx channel saturated at -16384 counts"), std::string::npos);
    status.abort = AbortEvent{AbortReason::kDisconnected, WrenchComponent::kFx, 0.0F};
    status.connected = false;
    const std::string text = format(status);
    EXPECT_NE(text.find("JR3 DISCONNECTED"), std::string::npos);
    EXPECT_NE(text.find("sensor disconnected"), std::string::npos);
}

TEST(StatusText, SmallBufferIsCutShortTerminatedAndReported) {
    std::array<char, 40> buffer{};
    buffer.fill('x');
    std::size_t length = 0;
    EXPECT_EQ(format_status(example(), buffer, length), hal::Status::kOverflow);
    EXPECT_EQ(length, buffer.size() - 1);
    EXPECT_EQ(buffer.back(), '\0');
    EXPECT_EQ(std::string(buffer.data()).size(), length);
    std::array<char, 0> none{};
    EXPECT_EQ(format_status(example(), none, length), hal::Status::kInvalidArgument);
}

}  // namespace
}  // namespace mitpar::firmware::force_io

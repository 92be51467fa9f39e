#include "toolchain/mitpar_load/monitor_dialogue.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace mitpar::load {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::string& toml) {
    try {
        parse_dialogue(toml, "lab.toml");
    } catch (const std::runtime_error& error) {
        return error.what();
    }
    ADD_FAILURE() << "accepted:\n" << toml;
    return {};
}

TEST(MonitorDialogue, ShippedMotorolaFileMatchesTheBuiltInDefault) {
    EXPECT_EQ(load_dialogue(MITPAR_SOURCE_DIR "/toolchain/mitpar_load/monitors/motorola_bug.toml"),
              MonitorDialogue{});
}

TEST(MonitorDialogue, KeysLeftOutKeepTheDefault) {
    const MonitorDialogue dialogue = parse_dialogue("prompt = \"IRONICS>\"\n", "lab.toml");
    MonitorDialogue expected;
    expected.prompt = "IRONICS>";
    EXPECT_EQ(dialogue, expected);
}

TEST(MonitorDialogue, BadFilesNameFileLineAndKey) {
    EXPECT_EQ(error_of("prompt = \"X>\"\npromt = \"Y>\"\n"), "lab.toml:2: unknown key 'promt'");
    EXPECT_EQ(error_of("\nrecord_echo = \"yes\"\n"),
              "lab.toml:2: key 'record_echo' must be true or false, not 'yes'");
    EXPECT_EQ(error_of("error_replies = [\"x\", 3]\n"),
              "lab.toml:1: key 'error_replies' must be an array of strings, not 3");
    EXPECT_EQ(error_of("prompt = \"\"\n"), "lab.toml: key 'prompt' must not be empty");
    EXPECT_EQ(error_of("wake_attempts = 0\n"),
              "lab.toml: key 'wake_attempts' must be at least 1, not 0");
    EXPECT_THAT(error_of("prompt = \n"), HasSubstr("lab.toml:1: "));
    EXPECT_THROW(load_dialogue("/nonexistent/monitor.toml"), std::runtime_error);
}

}  // namespace
}  // namespace mitpar::load

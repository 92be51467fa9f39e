// The harness itself, on hand-assembled 68020 code: console output, the monitor
// return, exception processing through a VBR the program sets, and the limits.
#include "toolchain/boot_harness/boot_harness.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace mitpar::toolchain {
namespace {

constexpr std::uint32_t kCode = 0x10000;
constexpr std::uint32_t kTable = 0x20000;
constexpr std::uint32_t kHandler = 0x30000;

// Big-endian words to bytes.
std::vector<std::uint8_t> words(std::initializer_list<std::uint16_t> list) {
    std::vector<std::uint8_t> bytes;
    for (std::uint16_t w : list) {
        bytes.push_back(static_cast<std::uint8_t>(w >> 8));
        bytes.push_back(static_cast<std::uint8_t>(w));
    }
    return bytes;
}

// move.b #c, (0xFFFE0007).l  -- write c to the DUART's channel A transmit register
std::vector<std::uint16_t> put_char(char c) {
    return {0x13FC, static_cast<std::uint16_t>(c), 0xFFFE, 0x0007};
}

std::vector<std::uint8_t> program(std::initializer_list<std::vector<std::uint16_t>> parts) {
    std::vector<std::uint8_t> bytes;
    for (const auto& part : parts) {
        for (std::uint16_t w : part) {
            bytes.push_back(static_cast<std::uint8_t>(w >> 8));
            bytes.push_back(static_cast<std::uint8_t>(w));
        }
    }
    return bytes;
}

const std::vector<std::uint16_t> kMonitorReturn = {0x4E4F, 0x0063};  // trap #15; dc.w .RETURN

TEST(BootHarness, ConsoleOutputAndMonitorReturn) {
    BootHarness harness;
    harness.load(kCode, program({put_char('O'), put_char('K'), kMonitorReturn}));
    const BootResult result = harness.run(kCode, 1000);
    EXPECT_EQ(result.stop, BootStop::kReturnedToMonitor);
    EXPECT_EQ(result.console, "OK");
}

TEST(BootHarness, TrapWithoutReturnCodeIsReportedAsCaughtByTheMonitor) {
    BootHarness harness;
    harness.load(kCode, program({{0x4E4F, 0x0020}}));  // trap #15; dc.w .OUTCHR (not modelled)
    const BootResult result = harness.run(kCode, 1000);
    EXPECT_EQ(result.stop, BootStop::kMonitorCaughtVector);
    EXPECT_EQ(result.vector, 47u);
}

TEST(BootHarness, IllegalInstructionVectorsThroughTheProgramsVbrWithAFormatZeroFrame) {
    BootHarness harness;
    // move.l #kTable, d0; movec d0, vbr; illegal
    harness.load(kCode, program({{0x203C, 0x0002, 0x0000}, {0x4E7B, 0x0801}, {0x4AFC}}));
    // handler: put 'H'; then return to the monitor so the run ends.
    harness.load(kHandler, program({put_char('H'), kMonitorReturn}));
    std::vector<std::uint8_t> table(256 * 4);
    for (unsigned v = 0; v < 256; ++v) {
        const std::uint32_t target = v == 47 ? 0xFFF00000 + 4 * 47 : kHandler;
        table[4 * v] = static_cast<std::uint8_t>(target >> 24);
        table[4 * v + 1] = static_cast<std::uint8_t>(target >> 16);
        table[4 * v + 2] = static_cast<std::uint8_t>(target >> 8);
        table[4 * v + 3] = static_cast<std::uint8_t>(target);
    }
    harness.load(kTable, table);

    const BootResult result = harness.run(kCode, 1000);
    EXPECT_EQ(result.stop, BootStop::kReturnedToMonitor);
    EXPECT_EQ(result.console, "H");
    EXPECT_EQ(result.exceptions_taken, 1u);
}

TEST(BootHarness, RunawayCodeStopsAtTheInstructionLimit) {
    BootHarness harness;
    harness.load(kCode, words({0x60FE}));  // bra.s *
    const BootResult result = harness.run(kCode, 500);
    EXPECT_EQ(result.stop, BootStop::kInstructionLimit);
    EXPECT_EQ(result.pc, kCode);
}

TEST(BootHarness, StopInstructionEndsTheRun) {
    BootHarness harness;
    harness.load(kCode, words({0x4E72, 0x2700}));
    EXPECT_EQ(harness.run(kCode, 100).stop, BootStop::kCpuStopped);
}

TEST(BootHarness, ConsoleInputIsReadThroughTheReceiver) {
    BootHarness harness;
    harness.queue_console_input("x");
    // move.b (0xFFFE0007).l, d0; move.b d0, (0xFFFE0007).l; trap #15 .RETURN
    harness.load(kCode,
                 program({{0x1039, 0xFFFE, 0x0007}, {0x13C0, 0xFFFE, 0x0007}, kMonitorReturn}));
    const BootResult result = harness.run(kCode, 100);
    EXPECT_EQ(result.console, "x");
}

TEST(BootHarness, LoadOutsideRamIsRefused) {
    BootHarness harness;
    const std::vector<std::uint8_t> bytes(16, 0);
    EXPECT_THROW(harness.load(0x000FFFF8, bytes), std::out_of_range);
}

}  // namespace
}  // namespace mitpar::toolchain

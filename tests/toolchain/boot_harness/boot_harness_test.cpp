// The harness itself, on hand-assembled 68020 code: console output, the monitor
// return, exception processing through a VBR the program sets, and the limits.
#include "toolchain/boot_harness/boot_harness.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <span>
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

// A device at 0xFFFF0000 that requests one level-3 interrupt (vector 0x40) from the
// `from`th instruction until a byte is written to it.
class OneShotInterrupt final : public HarnessDevices {
  public:
    explicit OneShotInterrupt(std::uint64_t from = 0) : from_(from) {}
    std::uint32_t read(std::uint32_t, unsigned) override { return 0; }
    void write(std::uint32_t address, unsigned, std::uint32_t) override {
        acknowledged_ = address == kDevice;
    }
    InterruptRequest poll(std::uint64_t instructions) override {
        return acknowledged_ || instructions < from_ ? InterruptRequest{}
                                                     : InterruptRequest{3, 0x40};
    }
    bool acknowledged() const { return acknowledged_; }

    static constexpr std::uint32_t kDevice = 0xFFFF0000;

  private:
    std::uint64_t from_;
    bool acknowledged_ = false;
};

std::vector<std::uint8_t> vector_table(std::uint32_t handler_at_0x40) {
    std::vector<std::uint8_t> table(256 * 4);
    for (unsigned v = 0; v < 256; ++v) {
        const std::uint32_t target = v == 0x40 ? handler_at_0x40 : 0xFFF00000 + 4 * v;
        for (unsigned b = 0; b < 4; ++b) {
            table[4 * v + b] = static_cast<std::uint8_t>(target >> (24 - 8 * b));
        }
    }
    return table;
}

// Runs main (which sets VBR to kTable) with the device attached; the device's handler
// acknowledges it (a byte write, which clears Z), puts 'I' and returns with RTE.
BootResult run_with_device(OneShotInterrupt& device, const std::vector<std::uint8_t>& main) {
    BootHarness harness;
    const DeviceWindow window{OneShotInterrupt::kDevice, 0x1000};
    harness.attach_devices(device, std::span(&window, 1));
    harness.load(kCode, main);
    // move.b #1, (0xFFFF0000).l; put 'I'; rte
    harness.load(kHandler, program({{0x13FC, 0x0001, 0xFFFF, 0x0000}, put_char('I'), {0x4E73}}));
    harness.load(kTable, vector_table(kHandler));
    return harness.run(kCode, 1000);
}

const std::vector<std::uint16_t> kSetVbrToTable = {0x203C, 0x0002, 0x0000, 0x4E7B, 0x0801};

TEST(BootHarness, DeviceInterruptWaitsForTheMaskAndReturnsThroughRte) {
    OneShotInterrupt device;
    // move.w #0x2300, sr (mask 3); moveq #20, d0; dbra d0, *; put 'A'; move.w #0x2004, sr
    // (mask 0, Z set: the interrupt comes here); beq.s over the 'X'; put 'X'; put 'B'
    const BootResult result = run_with_device(device, program({kSetVbrToTable,
                                                               {0x46FC, 0x2300},
                                                               {0x7014, 0x51C8, 0xFFFE},
                                                               put_char('A'),
                                                               {0x46FC, 0x2004, 0x6708},
                                                               put_char('X'),
                                                               put_char('B'),
                                                               kMonitorReturn}));
    EXPECT_EQ(result.stop, BootStop::kReturnedToMonitor);
    // Masked at level 3 through the loop, taken between the SR write and the branch,
    // which still sees Z.
    EXPECT_EQ(result.console, "AIB");
    EXPECT_EQ(result.interrupts_taken, 1u);
    EXPECT_EQ(result.exceptions_taken, 0u);
    EXPECT_TRUE(device.acknowledged());
}

TEST(BootHarness, InterruptBetweenACompareAndItsBranchKeepsTheConditionCodes) {
    OneShotInterrupt device(7);  // from the BRA on: the interrupt comes before the BEQ
    // move.w #0x2000, sr; moveq #5, d0; moveq #5, d1; cmp.l d0, d1 (Z); bra.s over a nop
    // (a new block); beq.s over the 'X'; put 'X'; put 'B'
    const BootResult result =
        run_with_device(device, program({kSetVbrToTable,
                                         {0x46FC, 0x2000},
                                         {0x7005, 0x7205, 0xB280, 0x6002, 0x4E71, 0x6708},
                                         put_char('X'),
                                         put_char('B'),
                                         kMonitorReturn}));
    EXPECT_EQ(result.stop, BootStop::kReturnedToMonitor);
    EXPECT_EQ(result.console, "IB");
    EXPECT_EQ(result.interrupts_taken, 1u);
}

TEST(BootHarness, FsaveWritesANullFrameUntilThe68881RanThenItsIdleFrame) {
    BootHarness harness;
    // lea 0x8000, sp; fsave -(sp); move.l sp, 0x9000; move.l (sp), 0x9004; frestore (sp)+;
    // fmove.l #3, fp0; fsave -(sp); move.l sp, 0x9008; move.l (sp), 0x900C;
    // frestore (sp)+; move.l sp, 0x9010; .RETURN
    harness.load(kCode, program({{0x4FF9, 0x0000, 0x8000},
                                 {0xF327},
                                 {0x23CF, 0x0000, 0x9000},
                                 {0x23D7, 0x0000, 0x9004},
                                 {0xF35F},
                                 {0xF23C, 0x4000, 0x0000, 0x0003},
                                 {0xF327},
                                 {0x23CF, 0x0000, 0x9008},
                                 {0x23D7, 0x0000, 0x900C},
                                 {0xF35F},
                                 {0x23CF, 0x0000, 0x9010},
                                 kMonitorReturn}));
    const BootResult result = harness.run(kCode, 100);
    ASSERT_EQ(result.stop, BootStop::kReturnedToMonitor);
    EXPECT_EQ(harness.peek32(0x9000), 0x8000u - 4);  // null frame: one long word
    EXPECT_EQ(harness.peek32(0x9004), 0u);
    EXPECT_EQ(harness.peek32(0x9008), 0x8000u - 28);  // idle frame
    EXPECT_EQ(harness.peek32(0x900C), 0x1F180000u);
    EXPECT_EQ(harness.peek32(0x9010), 0x8000u);  // FRESTORE took each by its size
    EXPECT_EQ(result.fsaves, 2u);
    EXPECT_EQ(result.frestores, 2u);
    EXPECT_EQ(result.exceptions_taken, 0u);
}

TEST(BootHarness, ConsoleInputWaitsForItsInstruction) {
    BootHarness harness;
    harness.queue_console_input("x", 50);
    // 1: btst #0, (0xFFFE0003).l (SRA RxRDY); beq.s 1b; move.b (0xFFFE0007).l, d0;
    // move.b d0, (0xFFFE0007).l; .RETURN
    harness.load(kCode, program({{0x0839, 0x0000, 0xFFFE, 0x0003, 0x67F6},
                                 {0x1039, 0xFFFE, 0x0007},
                                 {0x13C0, 0xFFFE, 0x0007},
                                 kMonitorReturn}));
    const BootResult result = harness.run(kCode, 1000);
    EXPECT_EQ(result.console, "x");
    EXPECT_GE(result.instructions, 50u);
}

TEST(BootHarness, LoadOutsideRamIsRefused) {
    BootHarness harness;
    const std::vector<std::uint8_t> bytes(16, 0);
    EXPECT_THROW(harness.load(0x000FFFF8, bytes), std::out_of_range);
}

}  // namespace
}  // namespace mitpar::toolchain

// MC68881 instructions against hand counts from host_sim/emulated/mc68881_timing.hpp's
// rows: the register-to-register time, plus for an outside operand the MPU's address
// calculation (its fea less the (An) read), 6 clocks per long word moved and the format's
// conversion. The best and cache columns are that time; the worst adds the instruction's
// fetch, 3 clocks per long word of it. Every row is estimated until checked against the
// MC68881 manual's table. Encodings as the GNU m68k assembler gives them (-m68020 -m68881).
#include <gtest/gtest.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "host_sim/emulated/cycle_model.hpp"
#include "tests/host_sim/emulated/cycle_expectations.hpp"

namespace mitpar::emulated {
namespace {

class FpuCycleModelTest : public ::testing::Test {
  protected:
    InstructionCost cost_of(std::vector<std::uint8_t> code) {
        const InstructionCost cost = testing::whole_instruction_cost(model_, std::move(code));
        EXPECT_TRUE(cost.known);
        EXPECT_EQ(cost.provenance, Provenance::kEstimated);
        return cost;
    }

    CycleModel model_;
};

using testing::expect_cycles;

TEST_F(FpuCycleModelTest, RegisterToRegisterOperationsAreTheTablesTimes) {
    // FMOVE.X FP0,FP1: 33; worst 33 + 3 (one long word of instruction) = 36.
    expect_cycles(cost_of({0xF2, 0x00, 0x00, 0x80}).cycles, 33, 33, 36);
    // FADD.X FP1,FP2: 51/51/54.
    expect_cycles(cost_of({0xF2, 0x00, 0x05, 0x22}).cycles, 51, 51, 54);
    // FMUL.X FP2,FP3: 71/71/74.
    expect_cycles(cost_of({0xF2, 0x00, 0x09, 0xA3}).cycles, 71, 71, 74);
    // FDIV.X FP3,FP4: 103/103/106.
    expect_cycles(cost_of({0xF2, 0x00, 0x0E, 0x20}).cycles, 103, 103, 106);
    // FSQRT.X FP0: 107/107/110.
    expect_cycles(cost_of({0xF2, 0x00, 0x00, 0x04}).cycles, 107, 107, 110);
}

TEST_F(FpuCycleModelTest, DoubleFromMemoryAddsTwoLongWordsAndTheConversion) {
    // FADD.D (A0),FP0: 51 + address (An) 0 + 2 x 6 + double conversion 4 = 67; worst 70.
    const InstructionCost cost = cost_of({0xF2, 0x10, 0x54, 0x22});
    expect_cycles(cost.cycles, 67, 67, 70);
    EXPECT_EQ(cost.reads, 2);
    EXPECT_EQ(cost.writes, 0);
}

TEST_F(FpuCycleModelTest, SingleFromDisplacementAddsTheAddressCalculation) {
    // FMUL.S (16,A0),FP1: 71 + address (d16,An) 5 - 4 = 1 + 1 x 6 + single conversion 4
    // = 82; worst 82 + 2 x 3 (a six-byte instruction, two long words) = 88.
    const InstructionCost cost = cost_of({0xF2, 0x28, 0x44, 0xA3, 0x00, 0x10});
    expect_cycles(cost.cycles, 82, 82, 88);
    EXPECT_EQ(cost.reads, 1);
}

TEST_F(FpuCycleModelTest, IntegerFromADataRegisterNeedsNoMemory) {
    // FDIV.L D0,FP2: 103 + one operand-register write 3 + integer conversion 10 = 116;
    // worst 119.
    const InstructionCost cost = cost_of({0xF2, 0x00, 0x41, 0x20});
    expect_cycles(cost.cycles, 116, 116, 119);
    EXPECT_EQ(cost.reads, 0);
}

TEST_F(FpuCycleModelTest, MemorySourceCostsMoreThanRegisterSource) {
    // The same FADD from a register and from memory: the memory form pays the transfer.
    const InstructionCost from_register = cost_of({0xF2, 0x00, 0x05, 0x22});
    const InstructionCost from_memory = cost_of({0xF2, 0x10, 0x54, 0x22});
    EXPECT_GT(from_memory.cycles.cache, from_register.cycles.cache);
}

TEST_F(FpuCycleModelTest, StoreDoubleConvertsAndWritesTwoLongWords) {
    // FMOVE.D FP3,-(A1): store 37 + double conversion 4 + address -(An) 5 - 4 = 1
    // + 2 x 6 = 54; worst 57.
    const InstructionCost cost = cost_of({0xF2, 0x21, 0x75, 0x80});
    expect_cycles(cost.cycles, 54, 54, 57);
    EXPECT_EQ(cost.writes, 2);
    EXPECT_EQ(cost.reads, 0);
}

TEST_F(FpuCycleModelTest, SavingTheCoprocessorForAnInterrupt) {
    // FMOVEM.X FP0-FP7,-(SP): 14 + 8 x 25 + address -(An) 1 = 215; 24 long-word writes.
    const InstructionCost registers = cost_of({0xF2, 0x27, 0xE0, 0xFF});
    expect_cycles(registers.cycles, 215, 215, 218);
    EXPECT_EQ(registers.writes, 24);
    // FMOVEM.L FPCR/FPSR/FPIAR,-(SP): 14 + 3 x 6 + 1 = 33; three writes.
    const InstructionCost control = cost_of({0xF2, 0x27, 0xBC, 0x00});
    expect_cycles(control.cycles, 33, 33, 36);
    EXPECT_EQ(control.writes, 3);
    // FSAVE -(SP): idle frame 47 + address 1 = 48, seven long words written.
    const InstructionCost save = cost_of({0xF3, 0x27});
    expect_cycles(save.cycles, 48, 48, 51);
    EXPECT_EQ(save.writes, 7);
    // FRESTORE (SP)+: 47 + address (An)+ 4 - 4 = 0 (cache column) = 47, seven reads.
    const InstructionCost restore = cost_of({0xF3, 0x5F});
    expect_cycles(restore.cycles, 47, 47, 50);
    EXPECT_EQ(restore.reads, 7);
}

TEST_F(FpuCycleModelTest, FloatingPointBranchEvaluatesThenBranches) {
    // FBNE.W *-84: condition 11, taken 11 + a taken Bcc's 6 (cache) = 17.
    const InstructionCost cost = cost_of({0xF2, 0x8E, 0xFF, 0xAA});
    expect_cycles(cost.cycles, 11, 11, 14);
    expect_cycles(cost.taken, 17, 17, 20);
    EXPECT_TRUE(cost.transfers_control);
}

}  // namespace
}  // namespace mitpar::emulated

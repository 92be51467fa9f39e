// Integer instructions against hand counts. Each expectation is the manual's table rows
// (MC68020 User's Manual, section 11, as host_sim/emulated/mc68020_timing.hpp has them)
// added the manual's way, written out next to it as best/cache/worst. The machine code is
// encoded by hand (the assembly in the comment, Motorola syntax).
#include "host_sim/emulated/cycle_model.hpp"
#include "tests/host_sim/emulated/cycle_expectations.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace mitpar::emulated {
namespace {

class CycleModelTest : public ::testing::Test {
  protected:
    // The cost of the one instruction in `code`, which must be all of it.
    InstructionCost cost_of(std::vector<std::uint8_t> code) {
        const InstructionCost cost = testing::whole_instruction_cost(model_, std::move(code));
        return cost;
    }

    CycleModel model_;
};

using testing::expect_cycles;

TEST_F(CycleModelTest, RegisterToRegisterMoveIsTheMoveTablesFirstEntry) {
    // MOVE.L D0,D1: MOVE table, Rn -> Dn: 0/2/3.
    const InstructionCost cost = cost_of({0x22, 0x00});
    expect_cycles(cost.cycles, 0, 2, 3);
    EXPECT_EQ(cost.reads, 0);
    EXPECT_EQ(cost.writes, 0);
    EXPECT_EQ(cost.provenance, Provenance::kManual);
    EXPECT_FALSE(cost.transfers_control);
}

TEST_F(CycleModelTest, AddFromPostIncrementAddsTheFetchEffectiveAddress) {
    // ADD.L (A0)+,D0: ADD <ea>,Dn 0/2/3 + fea (An)+ 4/4/4 = 4/6/7, one read.
    const InstructionCost cost = cost_of({0xD0, 0x98});
    expect_cycles(cost.cycles, 4, 6, 7);
    EXPECT_EQ(cost.reads, 1);
    EXPECT_EQ(cost.writes, 0);
}

TEST_F(CycleModelTest, AddToMemoryReadsAndWrites) {
    // ADD.L D0,(A0): ADD Dn,<ea> 3/4/6 + fea (An) 3/4/4 = 6/8/10, one read, one write.
    const InstructionCost cost = cost_of({0xD1, 0x90});
    expect_cycles(cost.cycles, 6, 8, 10);
    EXPECT_EQ(cost.reads, 1);
    EXPECT_EQ(cost.writes, 1);
}

TEST_F(CycleModelTest, MemoryToMemoryMoveUsesTheMoveTable) {
    // MOVE.L (A0),(A1): MOVE table, (An) -> (An): 6/7/9 (the table overlaps the source's
    // read with the destination's address: one clock under fea + MOVE Rn,(An) = 6/8/9).
    const InstructionCost cost = cost_of({0x22, 0x90});
    expect_cycles(cost.cycles, 6, 7, 9);
    EXPECT_EQ(cost.reads, 1);
    EXPECT_EQ(cost.writes, 1);
}

TEST_F(CycleModelTest, QuickFormsCarryTheirImmediateInTheOpcode) {
    // MOVEQ #5,D2: 0/2/3.
    expect_cycles(cost_of({0x74, 0x05}).cycles, 0, 2, 3);
    // ADDQ.L #1,D0: ADDQ #,Rn 0/2/3 (no immediate fetch).
    expect_cycles(cost_of({0x52, 0x80}).cycles, 0, 2, 3);
    // ADDQ.L #1,(A0): ADDQ #,<mem> 3/4/6 + fea (An) 3/4/4 = 6/8/10.
    expect_cycles(cost_of({0x52, 0x90}).cycles, 6, 8, 10);
}

TEST_F(CycleModelTest, ImmediateLongAddsTheFetchImmediateEffectiveAddress) {
    // ADDI.L #$12345678,D3: ADDI #,Dn 0/2/3 + fiea #<data>.L,Dn 1/4/5 = 1/6/8.
    const InstructionCost cost = cost_of({0x06, 0x83, 0x12, 0x34, 0x56, 0x78});
    expect_cycles(cost.cycles, 1, 6, 8);
    EXPECT_EQ(cost.provenance, Provenance::kManual);
}

TEST_F(CycleModelTest, LongMultiplyUsesTheWordImmediateRow) {
    // MULS.L D1,D2: MULS.L 41/43/44 + fiea #<data>.W,Dn 0/2/3 = 41/45/47 (the manual times
    // two-word instructions with the fiea table's word row).
    expect_cycles(cost_of({0x4C, 0x01, 0x28, 0x00}).cycles, 41, 45, 47);
    // MULS.W (A0),D0: MULS.W 25/27/28 + fea (An) 3/4/4 = 28/31/32.
    expect_cycles(cost_of({0xC1, 0xD0}).cycles, 28, 31, 32);
}

TEST_F(CycleModelTest, ShiftsByStaticAndDynamicCount) {
    // LSL.L #2,D0: static 1/4/4.
    expect_cycles(cost_of({0xE5, 0x88}).cycles, 1, 4, 4);
    // LSL.L D1,D0: dynamic 3/6/6.
    expect_cycles(cost_of({0xE3, 0xA8}).cycles, 3, 6, 6);
    // ASR.L #1,D0: 3/6/6.
    expect_cycles(cost_of({0xE2, 0x80}).cycles, 3, 6, 6);
}

TEST_F(CycleModelTest, ByteBranchTakenAndNotTaken) {
    // BEQ.S *+12: not taken 1/4/5 (Bcc.B), taken 3/6/9.
    const InstructionCost cost = cost_of({0x67, 0x0A});
    expect_cycles(cost.cycles, 1, 4, 5);
    expect_cycles(cost.taken, 3, 6, 9);
    EXPECT_TRUE(cost.transfers_control);
    EXPECT_EQ(cost.provenance, Provenance::kManual);
}

TEST_F(CycleModelTest, WordAndLongBranchesNotTakenCostMore) {
    // BNE.W *+10: not taken 3/6/7 (Bcc.W), taken 3/6/9.
    const InstructionCost word = cost_of({0x66, 0x00, 0x00, 0x08});
    expect_cycles(word.cycles, 3, 6, 7);
    expect_cycles(word.taken, 3, 6, 9);
    // BNE.L *+10: not taken 3/6/9 (Bcc.L), taken 3/6/9.
    const InstructionCost wide = cost_of({0x66, 0xFF, 0x00, 0x00, 0x00, 0x08});
    expect_cycles(wide.cycles, 3, 6, 9);
    expect_cycles(wide.taken, 3, 6, 9);
}

TEST_F(CycleModelTest, DecrementAndBranchLoopsBackAsATakenBranch) {
    // DBRA D0,*: looping back (count not expired) 3/6/9 as a taken Bcc; falling out
    // (count expired) 5/8/9, Bcc.W not taken 3/6/7 plus the count's decrement. The manual's
    // DBcc rows were not at hand: estimated (mc68020_timing.hpp).
    const InstructionCost cost = cost_of({0x51, 0xC8, 0xFF, 0xFE});
    expect_cycles(cost.taken, 3, 6, 9);
    expect_cycles(cost.cycles, 5, 8, 9);
    EXPECT_TRUE(cost.transfers_control);
    EXPECT_EQ(cost.provenance, Provenance::kEstimated);
}

TEST_F(CycleModelTest, BriefIndexSourceIsTheMoveTablesIndexRow) {
    // MOVE.L (8,A0,D1.L),D2: MOVE table, (d8,An,Xn) -> Rn: 4/9/11.
    const InstructionCost cost = cost_of({0x24, 0x30, 0x18, 0x08});
    expect_cycles(cost.cycles, 4, 9, 11);
    EXPECT_EQ(cost.reads, 1);
    EXPECT_EQ(cost.provenance, Provenance::kManual);
}

TEST_F(CycleModelTest, FullFormatIndexTimedByItsBaseDisplacementSize) {
    // MOVE.L (A0,D1.L),D2 in the full format with a null base displacement (extension
    // $1910): fea (B) 4/7/9 + MOVE Rn,Dn 0/2/3 = 4/9/12.
    const InstructionCost null_base = cost_of({0x24, 0x30, 0x19, 0x10});
    expect_cycles(null_base.cycles, 4, 9, 12);
    EXPECT_EQ(null_base.provenance, Provenance::kComposed);
    // MOVE.L ($1234,A0,D1.L*4),D2 (extension $1D20, word bd): fea (d16,B) 6/9/12 + 0/2/3
    // = 6/11/15.
    expect_cycles(cost_of({0x24, 0x30, 0x1D, 0x20, 0x12, 0x34}).cycles, 6, 11, 15);
    // MOVE.L ($12345678,A0,D1.L),D2 (extension $1930, long bd): fea (d32,B) 10/13/16 +
    // 0/2/3 = 10/15/19.
    expect_cycles(cost_of({0x24, 0x30, 0x19, 0x30, 0x12, 0x34, 0x56, 0x78}).cycles, 10, 15, 19);
    // ADD.L ($1234,A0,D1.L*4),D0: ADD <ea>,Dn 0/2/3 + fea (d16,B) 6/9/12 = 6/11/15.
    expect_cycles(cost_of({0xD0, 0xB0, 0x1D, 0x20, 0x12, 0x34}).cycles, 6, 11, 15);
}

TEST_F(CycleModelTest, MemoryIndirectReadsThePointerToo) {
    // MOVE.L ([8,A0],D1.L),D2 (extension $1925: word bd, post-indexed, null od): the
    // pointer and the operand are two reads; no row at hand, so estimated.
    const InstructionCost cost = cost_of({0x24, 0x30, 0x19, 0x25, 0x00, 0x08});
    EXPECT_EQ(cost.reads, 2);
    EXPECT_EQ(cost.provenance, Provenance::kEstimated);
    // Dearer than the same access without the indirection (6/11/15 above).
    EXPECT_GT(cost.cycles.cache, 11u);
}

TEST_F(CycleModelTest, MoveMultipleCountsARegisterPerTransfer) {
    // MOVEM.L D0-D7/A0-A6,-(SP): fifteen long writes.
    const InstructionCost cost = cost_of({0x48, 0xE7, 0xFF, 0xFE});
    EXPECT_EQ(cost.writes, 15);
    EXPECT_EQ(cost.reads, 0);
    // MOVEM.L (SP)+,D0-D1: two reads, cheaper than fifteen registers.
    const InstructionCost two = cost_of({0x4C, 0xDF, 0x00, 0x03});
    EXPECT_EQ(two.reads, 2);
    EXPECT_LT(two.cycles.cache, cost.cycles.cache);
}

TEST_F(CycleModelTest, CallsAndReturnsTransferControlAndUseTheStack) {
    // JSR (A0): the return address pushed.
    const InstructionCost call = cost_of({0x4E, 0x90});
    EXPECT_TRUE(call.transfers_control);
    EXPECT_EQ(call.writes, 1);
    // RTS: the return address popped.
    const InstructionCost ret = cost_of({0x4E, 0x75});
    EXPECT_TRUE(ret.transfers_control);
    EXPECT_EQ(ret.reads, 1);
}

TEST_F(CycleModelTest, UndecodableWordIsUnknownOneWordLongAndNotFree) {
    // $A000: line A, no 68020 instruction.
    unsigned length = 0;
    const std::vector<std::uint8_t> code = {0xA0, 0x00, 0x4E, 0x71};
    const InstructionCost cost = model_.cost(code, 0x10000, length);
    EXPECT_FALSE(cost.known);
    EXPECT_EQ(length, 2u);
    EXPECT_GT(cost.cycles.cache, 0u);
}

// A mix of the instructions GCC emits for the images, as `m68k-linux-gnu-objdump -d`
// prints them (MIT syntax).
const std::vector<std::uint8_t> kMix = {
    0x22, 0x00,                                      // movel %d0,%d1
    0xD0, 0x98,                                      // addl %a0@+,%d0
    0xD1, 0x90,                                      // addl %d0,%a0@
    0x22, 0x90,                                      // movel %a0@,%a1@
    0x74, 0x05,                                      // moveq #5,%d2
    0x52, 0x80,                                      // addql #1,%d0
    0x06, 0x83, 0x12, 0x34, 0x56, 0x78,              // addil #305419896,%d3
    0xB0, 0x81,                                      // cmpl %d1,%d0
    0x67, 0x0A,                                      // beqs 0x20
    0x66, 0x00, 0x00, 0x08,                          // bnew 0x20
    0x60, 0xFF, 0x00, 0x00, 0x00, 0x04,              // bral 0x20
    0x51, 0xC8, 0xFF, 0xFE,                          // dbf %d0,0x20
    0x24, 0x30, 0x18, 0x08,                          // movel %a0@(8,%d1:l),%d2
    0x24, 0x30, 0x1D, 0x20, 0x12, 0x34,              // movel %a0@(1234,%d1:l:4),%d2
    0x24, 0x30, 0x19, 0x30, 0x12, 0x34, 0x56, 0x78,  // movel %a0@(12345678,%d1:l),%d2
    0xF2, 0x00, 0x00, 0x80,                          // fmovex %fp0,%fp1
    0xF2, 0x00, 0x05, 0x22,                          // faddx %fp1,%fp2
    0xF2, 0x00, 0x09, 0xA3,                          // fmulx %fp2,%fp3
    0xF2, 0x00, 0x0E, 0x20,                          // fdivx %fp3,%fp4
    0xF2, 0x10, 0x54, 0x22,                          // faddd %a0@,%fp0
    0xF2, 0x28, 0x44, 0xA3, 0x00, 0x10,              // fmuls %a0@(16),%fp1
    0xF2, 0x00, 0x41, 0x20,                          // fdivl %d0,%fp2
    0xF2, 0x19, 0x55, 0x80,                          // fmoved %a1@+,%fp3
    0xF2, 0x21, 0x75, 0x80,                          // fmoved %fp3,%a1@-
    0xF2, 0x00, 0x00, 0x04,                          // fsqrtx %fp0,%fp0
    0xF2, 0x27, 0xE0, 0xFF,                          // fmovemx %fp0-%fp7,%sp@-
    0xF3, 0x27,                                      // fsave %sp@-
    0xF3, 0x5F,                                      // frestore %sp@+
    0x4C, 0x01, 0x28, 0x00,                          // mulsl %d1,%d2
    0x4E, 0x90,                                      // jsr %a0@
    0x4E, 0x75,                                      // rts
    0x43, 0xE8, 0x00, 0x0C,                          // lea %a0@(12),%a1
    0xF2, 0x8E, 0xFF, 0xAA,                          // fbne 0x20
    0xF2, 0x00, 0xA8, 0x00,                          // fmovel %fpsr,%d0
    0xF2, 0x27, 0xBC, 0x00,                          // fmoveml %fpiar/%fpsr/%fpcr,%sp@-
    0x48, 0xE7, 0xFF, 0xFE,                          // moveml %d0-%fp,%sp@-
    0xF2, 0x00, 0x00, 0x0E,                          // fsinx %fp0,%fp0
    0xE5, 0x88,                                      // lsll #2,%d0
    0xE3, 0xA8,                                      // lsll %d1,%d0
    0xE2, 0x80,                                      // asrl #1,%d0
    0xC1, 0xD0,                                      // mulsw %a0@,%d0
    0x52, 0x90,                                      // addql #1,%a0@
    0x4C, 0xDF, 0x00, 0x03,                          // moveml %sp@+,%d0-%d1
    0x66, 0xFF, 0x00, 0x00, 0x00, 0x04,              // bnel 0x9c
    0x4E, 0x71,                                      // nop
};

TEST_F(CycleModelTest, EveryInstructionOfAMixIsKnownAndItsCasesAreOrdered) {
    std::size_t offset = 0;
    unsigned instructions = 0;
    while (offset < kMix.size()) {
        unsigned length = 0;
        const InstructionCost cost =
            model_.cost(std::span(kMix).subspan(offset), 0x10000 + offset, length);
        SCOPED_TRACE(::testing::Message() << "instruction at offset " << offset);
        EXPECT_TRUE(cost.known);
        EXPECT_LE(cost.cycles.best, cost.cycles.cache);
        EXPECT_LE(cost.cycles.cache, cost.cycles.worst);
        EXPECT_LE(cost.taken.best, cost.taken.cache);
        EXPECT_LE(cost.taken.cache, cost.taken.worst);
        EXPECT_GT(cost.cycles.cache, 0u);
        offset += length;
        ++instructions;
    }
    EXPECT_EQ(offset, kMix.size());
    EXPECT_EQ(instructions, 45u);  // one a line above
}

}  // namespace
}  // namespace mitpar::emulated

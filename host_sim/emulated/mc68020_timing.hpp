// The MC68020's instruction times, from the MC68020 User's Manual, section 11
// ("Instruction Execution Timing"). The manual times an instruction as the sum of an
// effective-address table (fetch, fetch immediate, calculate or jump effective address)
// and an operation table; MOVE has its own table of source and destination. Each row
// here gives {best, cache, worst} clocks at zero wait states (cycles.hpp) and says how
// sure it is:
//   kManual    the manual's row, as the section's tables are reproduced in public
//              transcriptions of them; the cache column of the effective-address table
//              agrees with the 68020 timing of the Musashi emulator
//   kComposed  rows added the way the manual adds them, where the manual's own row for
//              the combination was not at hand (the method is exact for a register
//              destination and one clock pessimistic for some memory-to-memory moves)
//   kEstimated no row at hand: the nearest documented class, the reasoning at the row
#pragma once

#include <cstdint>

#include "host_sim/emulated/cycles.hpp"

namespace mitpar::emulated::mc68020 {

// The 68020's clock on the IV-3201A (board/ironics_iv3201a/board_table.hpp).
inline constexpr std::uint32_t kClockHz = 16'000'000;

struct Row {
    Cycles cycles;
    Provenance provenance = Provenance::kManual;

    // The manual's own method (an operation row plus an effective-address row) keeps the
    // weaker provenance of the two.
    friend constexpr Row operator+(const Row& a, const Row& b) {
        return {a.cycles + b.cycles, weakest(a.provenance, b.provenance)};
    }
};

// The manual's effective-address forms. The full-format modes are the manual's rows
// "(B)", "(d16,B)", "(d32,B)" (B: any base, An, PC or suppressed, with or without an
// index; the form does not change the time) and the memory-indirect ones.
enum class EaKind : std::uint8_t {
    kNone,
    kDataRegister,
    kAddressRegister,
    kIndirect,              // (An)
    kPostIncrement,         // (An)+
    kPreDecrement,          // -(An)
    kDisplacement,          // (d16,An), (d16,PC)
    kBriefIndex,            // (d8,An,Xn), (d8,PC,Xn)
    kAbsoluteShort,         // (xxx).W
    kAbsoluteLong,          // (xxx).L
    kImmediate,             // #<data>.B, #<data>.W
    kImmediateLong,         // #<data>.L
    kFullNoDisplacement,    // (B)
    kFullWordDisplacement,  // (d16,B)
    kFullLongDisplacement,  // (d32,B)
    kMemoryIndirect,        // ([bd,B],I,od), ([bd,B,I],od)
};

constexpr bool is_register(EaKind kind) {
    return kind == EaKind::kDataRegister || kind == EaKind::kAddressRegister;
}
constexpr bool is_immediate(EaKind kind) {
    return kind == EaKind::kImmediate || kind == EaKind::kImmediateLong;
}
constexpr bool is_memory(EaKind kind) {
    return kind != EaKind::kNone && !is_register(kind) && !is_immediate(kind);
}

// Fetch effective address (fea): computing the address and reading the operand,
// including the extension words' prefetch.
Row fetch_effective_address(EaKind kind);

// Fetch immediate effective address (fiea): an immediate source and the destination's
// address, for the immediate instructions and for two-word instructions (MULS.L, DIVU.L,
// bit-field ops, which the manual times with the #<data>.W row).
Row fetch_immediate_effective_address(EaKind destination, bool long_immediate);

// MOVE <source>,<destination>: the manual's MOVE table where the row is at hand,
// otherwise the source's fea plus MOVE Rn,<destination> (kComposed).
Row move(EaKind source, EaKind destination);

// Operation rows (add the effective-address time the comment names).
namespace op {
// Arithmetic and logical (ADD, SUB, AND, OR, CMP, EOR; ADDA, SUBA): + fea of <ea>.
inline constexpr Row kToRegister{{0, 2, 3}};      // <ea>,Dn / <ea>,An
inline constexpr Row kToMemory{{3, 4, 6}};        // Dn,<ea> (read-modify-write)
inline constexpr Row kCompareAddress{{1, 4, 4}};  // CMPA <ea>,An
// Immediate (ADDI, SUBI, ANDI, ORI, EORI; + fiea), quick (ADDQ, SUBQ; + fea), MOVEQ.
inline constexpr Row kImmediateToRegister{{0, 2, 3}};
inline constexpr Row kImmediateToMemory{{3, 4, 6}};
inline constexpr Row kMoveQuick{{0, 2, 3}};
// Single operand: + fea for a memory operand.
inline constexpr Row kSingleRegister{{0, 2, 3}};  // NEG, NEGX, NOT, CLR, TST Dn
inline constexpr Row kSingleMemory{{3, 4, 6}};    // NEG, NEGX, NOT <mem>
inline constexpr Row kTest{{0, 2, 3}};            // TST <ea>
inline constexpr Row kSwap{{1, 4, 4}};
// EXT, EXTB: Musashi's 68020 cache figure is 4, as SWAP's; SWAP's row.
inline constexpr Row kExtend{{1, 4, 4}, Provenance::kEstimated};
// CLR <mem> writes without reading: the read-modify-write row is an upper bound.
inline constexpr Row kClearMemory{{3, 4, 6}, Provenance::kEstimated};
// Scc: as CLR (the manual's Scc rows were not at hand).
inline constexpr Row kSetRegister{{1, 4, 4}, Provenance::kEstimated};
inline constexpr Row kSetMemory{{3, 4, 6}, Provenance::kEstimated};
// EXG: a register-to-register move.
inline constexpr Row kExchange{{0, 2, 3}, Provenance::kEstimated};
// Multiply and divide: word forms + fea; long forms + fiea (#<data>.W row).
inline constexpr Row kMultiplyWord{{25, 27, 28}};
inline constexpr Row kMultiplyLong{{41, 43, 44}};
inline constexpr Row kDivideUnsignedWord{{42, 44, 44}};
inline constexpr Row kDivideSignedWord{{54, 56, 57}};
inline constexpr Row kDivideUnsignedLong{{76, 78, 79}};
inline constexpr Row kDivideSignedLong{{88, 90, 91}};
// Shift and rotate: Dn by a static count (#), by a register count, memory by one (+ fea).
inline constexpr Row kLogicalShiftStatic{{1, 4, 4}};    // LSL, LSR #,Dn
inline constexpr Row kLogicalShiftDynamic{{3, 6, 6}};   // LSL, LSR Dx,Dy
inline constexpr Row kArithmeticShiftLeft{{5, 8, 8}};   // ASL Dn
inline constexpr Row kArithmeticShiftRight{{3, 6, 6}};  // ASR Dn
inline constexpr Row kRotate{{5, 8, 8}};                // ROL, ROR Dn
inline constexpr Row kLogicalShiftMemory{{5, 5, 6}};
inline constexpr Row kArithmeticShiftLeftMemory{{6, 6, 7}};
inline constexpr Row kArithmeticShiftRightMemory{{5, 5, 6}};
inline constexpr Row kRotateMemory{{7, 7, 7}};
// ROXL, ROXR: rotating through X takes longer than ROL/ROR; their rows were not at
// hand, so ROL's plus one bus-free microcycle pair (4 clocks).
inline constexpr Row kRotateExtend{{9, 12, 12}, Provenance::kEstimated};
inline constexpr Row kRotateExtendMemory{{7, 7, 7}, Provenance::kEstimated};
// Bit manipulation (BTST, BSET, BCLR, BCHG): Musashi's 68020 cache figure is 4 for the
// register and memory forms alike (+ ea); best and worst as SWAP's row.
inline constexpr Row kBitRegister{{1, 4, 4}, Provenance::kEstimated};
inline constexpr Row kBitMemory{{1, 4, 4}, Provenance::kEstimated};
// Bit field (BFEXTU, BFINS, ...): Musashi's cache figures 8 (register) and 15 (memory,
// extract), 10 and 17 (insert); best = cache - 3, worst = cache + 1 as the long-form
// multiply rows relate.
inline constexpr Row kBitFieldRegister{{5, 8, 9}, Provenance::kEstimated};
inline constexpr Row kBitFieldMemory{{12, 15, 16}, Provenance::kEstimated};
inline constexpr Row kBitFieldInsertRegister{{7, 10, 11}, Provenance::kEstimated};
inline constexpr Row kBitFieldInsertMemory{{14, 17, 18}, Provenance::kEstimated};
// Conditional branch.
inline constexpr Row kBranchTaken{{3, 6, 9}};
inline constexpr Row kBranchByteNotTaken{{1, 4, 5}};
inline constexpr Row kBranchWordNotTaken{{3, 6, 7}};
inline constexpr Row kBranchLongNotTaken{{3, 6, 9}};
// BRA as a taken Bcc.
inline constexpr Row kBranchAlways{{3, 6, 9}, Provenance::kEstimated};
// BSR: a taken branch and a long write of the return address (Musashi's cache figure 7).
inline constexpr Row kBranchSubroutine{{5, 7, 10}, Provenance::kEstimated};
// DBcc: the loop back (condition false, count not expired) as a taken branch; falling
// out, a word branch not taken (condition true) or that plus the count's decrement
// (count expired). Musashi's cache figure for the loop back is 6.
inline constexpr Row kDecrementBranchTaken{{3, 6, 9}, Provenance::kEstimated};
inline constexpr Row kDecrementConditionTrue{{3, 6, 7}, Provenance::kEstimated};
inline constexpr Row kDecrementExpired{{5, 8, 9}, Provenance::kEstimated};
// Control: JMP and JSR + the target's address (fea less the operand read is not
// separated here: fea is used, an upper bound); RTS reads the return address and
// refills the pipe.
inline constexpr Row kJump{{1, 4, 7}, Provenance::kEstimated};
inline constexpr Row kJumpSubroutine{{3, 5, 8}, Provenance::kEstimated};
inline constexpr Row kReturn{{9, 10, 12}, Provenance::kEstimated};
inline constexpr Row kReturnFromException{{20, 24, 26}, Provenance::kEstimated};
// LEA/PEA compute an address without reading it: Musashi's 68020 LEA is 2 + the
// address's cost; PEA adds a long write.
inline constexpr Row kLoadAddress{{0, 2, 3}, Provenance::kEstimated};
inline constexpr Row kPushAddress{{3, 5, 6}, Provenance::kEstimated};
// LINK.W / LINK.L (Musashi cache 5 and 6) and UNLK.
inline constexpr Row kLink{{3, 5, 7}, Provenance::kEstimated};
inline constexpr Row kLinkLong{{4, 6, 10}, Provenance::kEstimated};
inline constexpr Row kUnlink{{5, 6, 7}, Provenance::kEstimated};
// MOVEM: a fixed part plus per register (Musashi: 8 + n x 4 from memory, 4 + n x 4 to
// memory, cache case); best and worst scaled as the MOVE rows are.
inline constexpr Row kMoveMultipleFromMemoryBase{{6, 8, 9}, Provenance::kEstimated};
inline constexpr Row kMoveMultipleToMemoryBase{{3, 4, 5}, Provenance::kEstimated};
inline constexpr Row kMoveMultiplePerRegister{{3, 4, 4}, Provenance::kEstimated};
// TRAP and the other exception-making instructions: stack frame and vector fetch.
inline constexpr Row kTrap{{18, 20, 24}, Provenance::kEstimated};
// Status-register and control-register moves (MOVE to/from SR/CCR/USP, MOVEC, ANDI/ORI
// to SR, STOP, RESET, NOP): 12 for the writes that flush the pipe (Musashi's ANDI to SR
// and MOVEC), a register move for the rest.
inline constexpr Row kStatusWrite{{10, 12, 13}, Provenance::kEstimated};
inline constexpr Row kStatusRead{{1, 4, 4}, Provenance::kEstimated};
inline constexpr Row kNoOperation{{0, 2, 3}, Provenance::kEstimated};
// CHK: Musashi's cache figure 8 (no trap taken).
inline constexpr Row kCheck{{5, 8, 8}, Provenance::kEstimated};
// Decimal and extended arithmetic (ABCD, SBCD, ADDX, SUBX, NBCD): register form as a
// register ADD; memory form -(Ay),-(Ax) two reads and a write (Musashi cache 12).
inline constexpr Row kExtendedRegister{{0, 2, 3}, Provenance::kEstimated};
inline constexpr Row kExtendedMemory{{10, 12, 15}, Provenance::kEstimated};
// CMPM (Ay)+,(Ax)+: Musashi cache 9.
inline constexpr Row kCompareMemory{{7, 9, 10}, Provenance::kEstimated};
// Anything the model does not recognise: the cost of a long-form divide, so that an
// unknown instruction is not free. Counted apart (BlockCost::unknown).
inline constexpr Row kUnknown{{76, 78, 79}, Provenance::kEstimated};
}  // namespace op

}  // namespace mitpar::emulated::mc68020

// The MC68881's instruction times, as seen by the MC68020 that issues them. The MC68881
// User's Manual (section 8, "Instruction Execution Timing") times each instruction with
// the MPU and the coprocessor on one clock, zero-wait memory (three-clock reads and
// writes), coprocessor interface registers answering in three clocks except the
// response and save registers (five), and the coprocessor idle when the instruction
// starts; a time covers the whole dialogue (command, operand transfer, calculation,
// result) as the MPU waits for it.
//
// The register-to-register times below are the MC68881 column as it is usually quoted
// from that section (FADD 51, FMUL 71, FDIV 103, FSQRT 107 clocks...). They have not been
// checked against a copy of the table, so every row is kEstimated until they are. Where
// the operand comes from outside the coprocessor the model adds what section 8 describes
// for the start-up phase: the MPU's address calculation (its fea row less the operand
// read), one read and one operand-register write per long word of the operand (3 + 3
// clocks), and the conversion of that format to extended precision. The one time is the
// cache and best columns; the worst adds the instruction's fetch
// (fpu_instruction_cost.cpp).
#pragma once

#include <cstdint>

#include "host_sim/emulated/mc68020_timing.hpp"

namespace mitpar::emulated::mc68881 {

using mc68020::Row;

// One table entry: an operation with both operands in floating-point registers.
namespace op {
inline constexpr Row kMove{{33, 33, 33}, Provenance::kEstimated};     // FMOVE FPm,FPn
inline constexpr Row kAdd{{51, 51, 51}, Provenance::kEstimated};      // FADD, FSUB
inline constexpr Row kCompare{{33, 33, 33}, Provenance::kEstimated};  // FCMP
inline constexpr Row kTest{{33, 33, 33}, Provenance::kEstimated};     // FTST
inline constexpr Row kMultiply{{71, 71, 71}, Provenance::kEstimated};
inline constexpr Row kSingleMultiply{{59, 59, 59}, Provenance::kEstimated};  // FSGLMUL
inline constexpr Row kDivide{{103, 103, 103}, Provenance::kEstimated};
inline constexpr Row kSingleDivide{{69, 69, 69}, Provenance::kEstimated};  // FSGLDIV
inline constexpr Row kSquareRoot{{107, 107, 107}, Provenance::kEstimated};
inline constexpr Row kAbsolute{{35, 35, 35}, Provenance::kEstimated};      // FABS, FNEG
inline constexpr Row kInteger{{55, 55, 55}, Provenance::kEstimated};       // FINT, FINTRZ
inline constexpr Row kGetExponent{{45, 45, 45}, Provenance::kEstimated};   // FGETEXP, FGETMAN
inline constexpr Row kScale{{41, 41, 41}, Provenance::kEstimated};         // FSCALE
inline constexpr Row kRemainder{{100, 100, 100}, Provenance::kEstimated};  // FMOD, FREM
// Transcendental functions vary with the argument; the typical time is every column.
inline constexpr Row kSineCosine{{391, 391, 391}, Provenance::kEstimated};     // FSIN, FCOS
inline constexpr Row kSineAndCosine{{451, 451, 451}, Provenance::kEstimated};  // FSINCOS
inline constexpr Row kTangent{{473, 473, 473}, Provenance::kEstimated};
inline constexpr Row kArcTangent{{403, 403, 403}, Provenance::kEstimated};
inline constexpr Row kArcSineCosine{{581, 581, 581}, Provenance::kEstimated};  // FASIN, FACOS
inline constexpr Row kHyperbolic{{553, 553, 553},
                                 Provenance::kEstimated};  // FSINH, FCOSH, FTANH, FATANH
inline constexpr Row kExponential{{497, 497, 497},
                                  Provenance::kEstimated};  // FETOX, FTWOTOX, FTENTOX, FETOXM1
inline constexpr Row kLogarithm{{525, 525, 525},
                                Provenance::kEstimated};  // FLOGN, FLOG2, FLOG10, FLOGNP1
inline constexpr Row kConstantRom{{29, 29, 29}, Provenance::kEstimated};  // FMOVECR
// Storing a register to the MPU or memory (FMOVE FPn,<ea>): the conversion out of
// extended precision, then the transfer (per long word, added by the model).
inline constexpr Row kMoveOut{{37, 37, 37}, Provenance::kEstimated};
// Control registers (FMOVE <ea>,FPcr / FPcr,<ea>; FMOVEM of control registers): the
// command and one long word each way, per register.
inline constexpr Row kControlRegisterBase{{14, 14, 14}, Provenance::kEstimated};
// FMOVEM.X: the command, then per register three long words through the operand
// register (3 x 6 clocks) and the register's internal move.
inline constexpr Row kMoveMultipleBase{{14, 14, 14}, Provenance::kEstimated};
inline constexpr Row kMoveMultiplePerRegister{{25, 25, 25}, Provenance::kEstimated};
// FSAVE and FRESTORE of the idle state frame (28 bytes, seven long words) or the null
// frame (one long word): the save-register read (5 clocks), then the frame.
inline constexpr Row kSaveIdle{{47, 47, 47}, Provenance::kEstimated};
inline constexpr Row kRestoreIdle{{47, 47, 47}, Provenance::kEstimated};
inline constexpr Row kSaveNull{{11, 11, 11}, Provenance::kEstimated};
// FBcc, FScc, FDBcc, FTRAPcc: the condition is evaluated from the FPSR by the
// coprocessor (one command, one response read); a taken FBcc refills the pipe as a
// taken Bcc does.
inline constexpr Row kConditionEvaluate{{11, 11, 11}, Provenance::kEstimated};
inline constexpr Row kBranchTaken = mc68020::op::kBranchTaken;
inline constexpr Row kNoOperation{{11, 11, 11}, Provenance::kEstimated};  // FNOP
}  // namespace op

// The 68881's external data formats.
enum class Format : std::uint8_t {
    kExtended,  // also a floating-point register source
    kByte,
    kWord,
    kLong,
    kSingle,
    kDouble,
    kPacked,
};

// Long words of the operand moved between the MPU and the coprocessor.
constexpr std::uint32_t long_words(Format format) {
    switch (format) {
        case Format::kByte:
        case Format::kWord:
        case Format::kLong:
        case Format::kSingle:
            return 1;
        case Format::kDouble:
            return 2;
        case Format::kExtended:
        case Format::kPacked:
            return 3;
    }
    return 1;
}

// One read by the MPU and one write to the operand register (or the reverse), per long
// word, at three clocks each (section 8's assumptions).
inline constexpr std::uint32_t kTransferClocksPerLongWord = 6;

// Conversion of a source format to extended precision inside the coprocessor: integers
// are normalised, single and double re-biased; packed decimal is converted digit by
// digit (hundreds of clocks).
Row conversion_in(Format format);

// An operation whose source is an operand outside the coprocessor: the register
// table's time plus the MPU's effective address, the transfer and the conversion. A
// data-register source costs no effective address and no memory read.
Row with_external_source(const Row& operation, Format format, mc68020::EaKind source);

// FMOVE FPn,<ea>: the conversion and the transfer out, then the MPU's effective address.
Row move_out(Format format, mc68020::EaKind destination);

}  // namespace mitpar::emulated::mc68881

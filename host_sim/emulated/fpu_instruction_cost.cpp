#include "host_sim/emulated/fpu_instruction_cost.hpp"

#include <bit>

#include "host_sim/emulated/mc68881_timing.hpp"
#include "host_sim/emulated/operand_decoder.hpp"

namespace mitpar::emulated {

using mc68020::EaKind;
using mc68020::Row;
using mc68881::Format;
namespace fop = mc68881::op;

namespace {

// The command word's source/destination format field.
Format format_of(unsigned field) {
    switch (field) {
        case 0:
            return Format::kLong;
        case 1:
            return Format::kSingle;
        case 2:
            return Format::kExtended;
        case 4:
            return Format::kWord;
        case 5:
            return Format::kDouble;
        case 6:
            return Format::kByte;
        default:
            return Format::kPacked;  // 3 and 7: packed decimal, static or dynamic k-factor
    }
}

unsigned immediate_bytes(Format format) {
    switch (format) {
        case Format::kByte:
        case Format::kWord:
            return 2;
        case Format::kLong:
        case Format::kSingle:
            return 4;
        case Format::kDouble:
            return 8;
        case Format::kExtended:
        case Format::kPacked:
            return 12;
    }
    return 4;
}

// The operation table row for a cpGEN opmode (the command word's low seven bits);
// `known` false for an opmode the 68881 does not have.
Row operation(unsigned opmode, bool& known) {
    known = true;
    if (opmode >= 0x30 && opmode <= 0x37) {
        return fop::kSineAndCosine;
    }
    switch (opmode) {
        case 0x00:
            return fop::kMove;
        case 0x01:
        case 0x03:
            return fop::kInteger;
        case 0x02:
        case 0x09:
        case 0x0D:
        case 0x19:
            return fop::kHyperbolic;
        case 0x04:
            return fop::kSquareRoot;
        case 0x06:
        case 0x14:
        case 0x15:
        case 0x16:
            return fop::kLogarithm;
        case 0x08:
        case 0x10:
        case 0x11:
        case 0x12:
            return fop::kExponential;
        case 0x0A:
            return fop::kArcTangent;
        case 0x0C:
        case 0x1C:
            return fop::kArcSineCosine;
        case 0x0E:
        case 0x1D:
            return fop::kSineCosine;
        case 0x0F:
            return fop::kTangent;
        case 0x18:
        case 0x1A:
            return fop::kAbsolute;
        case 0x1E:
        case 0x1F:
            return fop::kGetExponent;
        case 0x20:
            return fop::kDivide;
        case 0x21:
        case 0x25:
            return fop::kRemainder;
        case 0x22:
        case 0x28:
            return fop::kAdd;
        case 0x23:
            return fop::kMultiply;
        case 0x24:
            return fop::kSingleDivide;
        case 0x26:
            return fop::kScale;
        case 0x27:
            return fop::kSingleMultiply;
        case 0x38:
            return fop::kCompare;
        case 0x3A:
            return fop::kTest;
        default:
            known = false;
            return mc68020::op::kUnknown;
    }
}

// The operand that is an effective address (not a floating-point register).
DecodedOperand effective_address(const DecodedOperands& operands) {
    for (unsigned i = 0; i < operands.count; ++i) {
        if (operands.operand[i].kind != EaKind::kNone) {
            return operands.operand[i];
        }
    }
    return {};
}

std::uint8_t transfers(const DecodedOperand& ea, std::uint32_t long_words) {
    if (!mc68020::is_memory(ea.kind)) {
        return 0;
    }
    return static_cast<std::uint8_t>(long_words);
}

std::uint8_t pointer_reads(const DecodedOperand& ea) {
    return ea.kind == EaKind::kMemoryIndirect ? 1 : 0;
}

// The MPU's address calculation for an operand the coprocessor's transfer reads or
// writes: the fea row less the (An) row's operand read.
Row address_only(EaKind kind) {
    if (!mc68020::is_memory(kind)) {
        return {{0, 0, 0}};
    }
    const Row fea = mc68020::fetch_effective_address(kind);
    const Cycles read = mc68020::fetch_effective_address(EaKind::kIndirect).cycles;
    return {
        {fea.cycles.best - read.best, fea.cycles.cache - read.cache, fea.cycles.worst - read.worst},
        fea.provenance};
}

Row per_register(const Row& row, std::uint32_t count) {
    return {{row.cycles.best * count, row.cycles.cache * count, row.cycles.worst * count},
            row.provenance};
}

InstructionCost from_row(const Row& row) {
    InstructionCost cost;
    cost.cycles = row.cycles;
    cost.taken = row.cycles;
    cost.provenance = row.provenance;
    return cost;
}

InstructionCost general(std::span<const std::uint8_t> code, const cs_m68k& detail) {
    const std::uint16_t command = word_at(code, 2);
    const unsigned kind = command >> 13;
    const Format format = format_of((command >> 10) & 7);
    const DecodedOperands operands = decode_operands(detail, code, immediate_bytes(format));
    const DecodedOperand ea = effective_address(operands);
    InstructionCost cost;
    switch (kind) {
        case 0:    // FPm,FPn
        case 2: {  // <ea>,FPn (or FMOVECR)
            if (kind == 2 && ((command >> 10) & 0x3F) == 0x17) {
                return from_row(fop::kConstantRom);
            }
            bool known = true;
            const Row row = operation(command & 0x7F, known);
            if (kind == 0) {
                cost = from_row(row);
            } else {
                cost = from_row(mc68881::with_external_source(row, format, ea.kind));
                cost.reads = static_cast<std::uint8_t>(transfers(ea, mc68881::long_words(format)) +
                                                       pointer_reads(ea));
            }
            cost.known = known;
            return cost;
        }
        case 3: {  // FMOVE FPn,<ea>
            cost = from_row(mc68881::move_out(format, ea.kind));
            cost.writes = transfers(ea, mc68881::long_words(format));
            cost.reads = pointer_reads(ea);
            return cost;
        }
        case 4:    // <ea> to control registers
        case 5: {  // control registers to <ea>
            const std::uint32_t count = std::popcount(static_cast<unsigned>((command >> 10) & 7));
            const std::uint32_t clocks =
                mc68020::is_memory(ea.kind) ? mc68881::kTransferClocksPerLongWord : 3;
            cost = from_row(
                fop::kControlRegisterBase +
                per_register(Row{{clocks, clocks, clocks}, Provenance::kEstimated}, count) +
                address_only(ea.kind));
            (kind == 4 ? cost.reads : cost.writes) = transfers(ea, count);
            cost.reads = static_cast<std::uint8_t>(cost.reads + pointer_reads(ea));
            return cost;
        }
        default: {  // 6, 7: FMOVEM of data registers, to them or from them
            const bool dynamic_list = ((command >> 11) & 1) != 0;
            const std::uint32_t count =
                dynamic_list ? 8 : std::popcount(static_cast<unsigned>(command & 0xFF));
            cost = from_row(fop::kMoveMultipleBase +
                            per_register(fop::kMoveMultiplePerRegister, count) +
                            address_only(ea.kind));
            if (dynamic_list) {
                cost.provenance = Provenance::kEstimated;  // all eight assumed
            }
            (kind == 6 ? cost.reads : cost.writes) = transfers(ea, 3 * count);
            cost.reads = static_cast<std::uint8_t>(cost.reads + pointer_reads(ea));
            return cost;
        }
    }
}

}  // namespace

namespace {

InstructionCost by_type(std::span<const std::uint8_t> code, const cs_m68k& detail);

// The MC68881's tables give one time, measured with the instruction in the MPU's cache: it
// is the cache column, and the best case too (the dialogue with the coprocessor does not
// overlap other instructions). The worst case adds the instruction's fetch, one
// three-clock read per long word of it, as the 68020's worst-case column does.
Cycles columns(const Cycles& measured, std::size_t length) {
    const auto fetch = static_cast<std::uint32_t>(3 * ((length + 3) / 4));
    return {measured.cache, measured.cache, measured.cache + fetch};
}

}  // namespace

InstructionCost fpu_instruction_cost(std::span<const std::uint8_t> code, const cs_m68k& detail) {
    InstructionCost cost = by_type(code, detail);
    cost.cycles = columns(cost.cycles, code.size());
    cost.taken = columns(cost.taken, code.size());
    return cost;
}

namespace {

InstructionCost by_type(std::span<const std::uint8_t> code, const cs_m68k& detail) {
    const std::uint16_t opword = word_at(code, 0);
    const unsigned type = (opword >> 6) & 7;
    InstructionCost cost;
    switch (type) {
        case 0:
            return general(code, detail);
        case 1: {  // FScc, FDBcc, FTRAPcc
            const unsigned mode = (opword >> 3) & 7;
            const DecodedOperands operands = decode_operands(detail, code, 2);
            if (mode == 1) {  // FDBcc
                cost.cycles = (fop::kConditionEvaluate + mc68020::op::kDecrementExpired).cycles;
                cost.taken = (fop::kConditionEvaluate + mc68020::op::kDecrementBranchTaken).cycles;
                cost.transfers_control = true;
                cost.provenance = Provenance::kEstimated;
                return cost;
            }
            const DecodedOperand ea = effective_address(operands);
            if (mode == 7 && (opword & 7) >= 2) {  // FTRAPcc, the trap not taken
                return from_row(fop::kConditionEvaluate);
            }
            cost = from_row(fop::kConditionEvaluate +
                            (mc68020::is_memory(ea.kind)
                                 ? mc68020::op::kSetMemory + address_only(ea.kind)
                                 : mc68020::op::kSetRegister));
            cost.writes = transfers(ea, 1);
            cost.reads = pointer_reads(ea);
            return cost;
        }
        case 2:
        case 3: {  // FBcc.W, FBcc.L (FNOP is FBF.W with a zero displacement)
            if (opword == 0xF280 && word_at(code, 2) == 0) {
                return from_row(fop::kNoOperation);
            }
            cost = from_row(fop::kConditionEvaluate);
            cost.taken = (fop::kConditionEvaluate + fop::kBranchTaken).cycles;
            cost.transfers_control = true;
            cost.provenance = Provenance::kEstimated;
            return cost;
        }
        case 4:    // FSAVE
        case 5: {  // FRESTORE
            const DecodedOperands operands = decode_operands(detail, code, 0);
            const DecodedOperand ea = effective_address(operands);
            constexpr std::uint32_t kIdleFrameLongWords = 7;
            cost =
                from_row((type == 4 ? fop::kSaveIdle : fop::kRestoreIdle) + address_only(ea.kind));
            (type == 4 ? cost.writes : cost.reads) = transfers(ea, kIdleFrameLongWords);
            cost.reads = static_cast<std::uint8_t>(cost.reads + pointer_reads(ea));
            return cost;
        }
        default:
            cost = from_row(mc68020::op::kUnknown);
            cost.known = false;
            return cost;
    }
}

}  // namespace

}  // namespace mitpar::emulated

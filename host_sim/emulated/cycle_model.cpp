#include "host_sim/emulated/cycle_model.hpp"

#include <capstone/capstone.h>

#include <bit>
#include <stdexcept>
#include <string>

#include "host_sim/emulated/fpu_instruction_cost.hpp"
#include "host_sim/emulated/mc68020_timing.hpp"
#include "host_sim/emulated/operand_decoder.hpp"

namespace mitpar::emulated {

using mc68020::EaKind;
using mc68020::fetch_effective_address;
using mc68020::fetch_immediate_effective_address;
using mc68020::is_memory;
using mc68020::is_register;
using mc68020::Row;
namespace op = mc68020::op;

namespace {

constexpr bool between(unsigned id, m68k_insn first, m68k_insn last) {
    return id >= static_cast<unsigned>(first) && id <= static_cast<unsigned>(last);
}

constexpr Row kFree{{0, 0, 0}};

// The address calculation alone, for instructions that use an address without reading
// it (JMP, JSR, LEA, PEA, MOVEM): the fea row less the (An) row's operand read.
Row address_only(EaKind kind) {
    if (!is_memory(kind)) {
        return kFree;
    }
    const Row fea = fetch_effective_address(kind);
    const Cycles read = fetch_effective_address(EaKind::kIndirect).cycles;
    return {
        {fea.cycles.best - read.best, fea.cycles.cache - read.cache, fea.cycles.worst - read.worst},
        weakest(fea.provenance, Provenance::kEstimated)};
}

Row times(const Row& row, std::uint32_t count) {
    return {{row.cycles.best * count, row.cycles.cache * count, row.cycles.worst * count},
            row.provenance};
}

// What the rules produce before the bookkeeping of InstructionCost.
struct Rule {
    Row fallthrough;
    Row taken;
    bool transfers_control = false;
    unsigned reads = 0;
    unsigned writes = 0;
    bool known = true;
};

Rule plain(const Row& row, unsigned reads = 0, unsigned writes = 0) {
    return {row, row, false, reads, writes, true};
}

Rule jump(const Row& row, unsigned reads = 0, unsigned writes = 0) {
    return {row, row, true, reads, writes, true};
}

Rule unknown() {
    return {op::kUnknown, op::kUnknown, false, 0, 0, false};
}

unsigned memory(EaKind kind) {
    return is_memory(kind) ? 1 : 0;
}
unsigned pointer(EaKind kind) {
    return kind == EaKind::kMemoryIndirect ? 1 : 0;
}

// Extension bytes of an immediate operand (0: it is in the opcode word).
unsigned immediate_bytes(unsigned id, const cs_m68k& detail) {
    switch (id) {
        case M68K_INS_MOVEQ:
        case M68K_INS_ADDQ:
        case M68K_INS_SUBQ:
        case M68K_INS_ASL:
        case M68K_INS_ASR:
        case M68K_INS_LSL:
        case M68K_INS_LSR:
        case M68K_INS_ROL:
        case M68K_INS_ROR:
        case M68K_INS_ROXL:
        case M68K_INS_ROXR:
        case M68K_INS_TRAP:
        case M68K_INS_BKPT:
            return 0;
        case M68K_INS_BTST:
        case M68K_INS_BSET:
        case M68K_INS_BCLR:
        case M68K_INS_BCHG:
        case M68K_INS_STOP:
        case M68K_INS_RTD:
            return 2;
        default:
            break;
    }
    if (detail.op_size.type == M68K_SIZE_TYPE_CPU &&
        detail.op_size.cpu_size == M68K_CPU_SIZE_LONG) {
        return 4;
    }
    return 2;
}

bool is_long(const cs_m68k& detail) {
    return detail.op_size.type == M68K_SIZE_TYPE_CPU &&
           detail.op_size.cpu_size == M68K_CPU_SIZE_LONG;
}

// ADD, SUB, AND, OR, EOR, CMP and the address forms.
Rule arithmetic(unsigned id, const DecodedOperand& source, const DecodedOperand& destination) {
    if (is_register(destination.kind)) {
        const Row row = id == M68K_INS_CMPA ? op::kCompareAddress : op::kToRegister;
        return plain(row + fetch_effective_address(source.kind),
                     memory(source.kind) + pointer(source.kind));
    }
    return plain(op::kToMemory + fetch_effective_address(destination.kind),
                 1 + pointer(destination.kind), 1);
}

Rule immediate(unsigned id, bool long_size, const DecodedOperand& destination) {
    if (destination.special_register) {  // to CCR or SR
        return plain(op::kStatusWrite);
    }
    const Row address = fetch_immediate_effective_address(destination.kind, long_size);
    if (!is_memory(destination.kind)) {
        return plain(op::kImmediateToRegister + address);
    }
    if (id == M68K_INS_CMPI) {
        // CMPI reads and compares, as CMP <ea>,Dn's row does; no write.
        return plain(Row{op::kToRegister.cycles, Provenance::kEstimated} + address,
                     1 + pointer(destination.kind));
    }
    return plain(op::kImmediateToMemory + address, 1 + pointer(destination.kind), 1);
}

Rule quick(const DecodedOperand& destination) {
    if (!is_memory(destination.kind)) {
        return plain(op::kImmediateToRegister);
    }
    return plain(op::kImmediateToMemory + fetch_effective_address(destination.kind),
                 1 + pointer(destination.kind), 1);
}

Rule move(const DecodedOperand& source, const DecodedOperand& destination) {
    if (destination.special_register) {  // MOVE to SR, CCR, USP
        return plain(op::kStatusWrite + fetch_effective_address(source.kind),
                     memory(source.kind) + pointer(source.kind));
    }
    if (source.special_register) {  // MOVE from SR, CCR, USP
        return plain(op::kStatusRead + address_only(destination.kind), pointer(destination.kind),
                     memory(destination.kind));
    }
    return plain(mc68020::move(source.kind, destination.kind),
                 memory(source.kind) + pointer(source.kind) + pointer(destination.kind),
                 memory(destination.kind));
}

// NEG, NEGX, NOT, CLR, TAS, NBCD and Scc: one operand, read-modify-write in memory.
Rule single(const Row& in_register, const Row& in_memory, const DecodedOperand& operand,
            bool reads_memory) {
    if (!is_memory(operand.kind)) {
        return plain(in_register);
    }
    return plain(in_memory + fetch_effective_address(operand.kind),
                 (reads_memory ? 1 : 0) + pointer(operand.kind), 1);
}

Rule shift(unsigned id, const DecodedOperands& operands) {
    const bool left = id == M68K_INS_ASL;
    const bool logical = id == M68K_INS_LSL || id == M68K_INS_LSR;
    const bool extend = id == M68K_INS_ROXL || id == M68K_INS_ROXR;
    if (operands.count == 1) {  // memory, by one bit
        const Row row = logical              ? op::kLogicalShiftMemory
                        : extend             ? op::kRotateExtendMemory
                        : id == M68K_INS_ASL ? op::kArithmeticShiftLeftMemory
                        : id == M68K_INS_ASR ? op::kArithmeticShiftRightMemory
                                             : op::kRotateMemory;
        const DecodedOperand& operand = operands.operand[0];
        return plain(row + fetch_effective_address(operand.kind), 1 + pointer(operand.kind), 1);
    }
    if (logical) {
        return plain(operands.operand[0].kind == EaKind::kDataRegister ? op::kLogicalShiftDynamic
                                                                       : op::kLogicalShiftStatic);
    }
    if (extend) {
        return plain(op::kRotateExtend);
    }
    if (id == M68K_INS_ASL || id == M68K_INS_ASR) {
        return plain(left ? op::kArithmeticShiftLeft : op::kArithmeticShiftRight);
    }
    return plain(op::kRotate);
}

Rule bit(unsigned id, const DecodedOperand& number, const DecodedOperand& destination) {
    const bool immediate_number = mc68020::is_immediate(number.kind);
    const unsigned writes = id == M68K_INS_BTST ? 0 : 1;
    if (!is_memory(destination.kind)) {
        return plain(op::kBitRegister + (immediate_number ? fetch_immediate_effective_address(
                                                                EaKind::kDataRegister, false)
                                                          : kFree));
    }
    const Row address = immediate_number
                            ? fetch_immediate_effective_address(destination.kind, false)
                            : fetch_effective_address(destination.kind);
    return plain(op::kBitMemory + address, 1 + pointer(destination.kind), writes);
}

Rule bit_field(unsigned id, const DecodedOperands& operands) {
    // The field's operand is the first for all but BFINS (Dn,<ea>{o:w}).
    const DecodedOperand& field = id == M68K_INS_BFINS ? operands.operand[1] : operands.operand[0];
    const bool insert = id == M68K_INS_BFINS;
    const bool writes_field =
        insert || id == M68K_INS_BFSET || id == M68K_INS_BFCLR || id == M68K_INS_BFCHG;
    if (!is_memory(field.kind)) {
        return plain((insert ? op::kBitFieldInsertRegister : op::kBitFieldRegister) +
                     fetch_immediate_effective_address(EaKind::kDataRegister, false));
    }
    return plain((insert ? op::kBitFieldInsertMemory : op::kBitFieldMemory) +
                     fetch_immediate_effective_address(field.kind, false),
                 1 + pointer(field.kind), writes_field ? 1 : 0);
}

Rule multiply_divide(unsigned id, const cs_m68k& detail, const DecodedOperand& source) {
    const bool long_form = id == M68K_INS_DIVSL || id == M68K_INS_DIVUL ||
                           (detail.op_size.type == M68K_SIZE_TYPE_CPU &&
                            detail.op_size.cpu_size == M68K_CPU_SIZE_LONG);
    Row row;
    if (id == M68K_INS_MULS || id == M68K_INS_MULU) {
        row = long_form ? op::kMultiplyLong : op::kMultiplyWord;
    } else if (id == M68K_INS_DIVU || id == M68K_INS_DIVUL) {
        row = long_form ? op::kDivideUnsignedLong : op::kDivideUnsignedWord;
    } else {
        row = long_form ? op::kDivideSignedLong : op::kDivideSignedWord;
    }
    // The manual times the two-word (long) forms with the fiea table's #<data>.W rows.
    const Row address = long_form ? fetch_immediate_effective_address(source.kind, false)
                                  : fetch_effective_address(source.kind);
    return plain(row + address, memory(source.kind) + pointer(source.kind));
}

Rule conditional_branch(const cs_m68k& detail) {
    const std::uint8_t size = detail.op_count > 0 ? detail.operands[0].br_disp.disp_size : 1;
    const Row not_taken = size == M68K_OP_BR_DISP_SIZE_BYTE   ? op::kBranchByteNotTaken
                          : size == M68K_OP_BR_DISP_SIZE_WORD ? op::kBranchWordNotTaken
                                                              : op::kBranchLongNotTaken;
    return {not_taken, op::kBranchTaken, true, 0, 0, true};
}

std::uint32_t register_count(const cs_m68k& detail) {
    for (unsigned i = 0; i < detail.op_count; ++i) {
        if (detail.operands[i].type == M68K_OP_REG_BITS) {
            return std::popcount(detail.operands[i].register_bits);
        }
    }
    return 0;
}

Rule move_multiple(const cs_m68k& detail, const DecodedOperands& operands) {
    const std::uint32_t count = register_count(detail);
    const bool to_memory = detail.op_count > 0 && detail.operands[0].type == M68K_OP_REG_BITS;
    const DecodedOperand& ea = to_memory ? operands.operand[1] : operands.operand[0];
    const Row base = to_memory ? op::kMoveMultipleToMemoryBase : op::kMoveMultipleFromMemoryBase;
    const Row row = base + address_only(ea.kind) + times(op::kMoveMultiplePerRegister, count);
    return to_memory ? plain(row, pointer(ea.kind), count) : plain(row, count + pointer(ea.kind));
}

Rule integer_rule(unsigned id, const cs_m68k& detail, const DecodedOperands& operands) {
    const DecodedOperand& first = operands.operand[0];
    const DecodedOperand& second = operands.operand[1];
    if (between(id, M68K_INS_BHS, M68K_INS_BLE)) {
        return conditional_branch(detail);
    }
    if (between(id, M68K_INS_DBT, M68K_INS_DBRA)) {
        if (id == M68K_INS_DBT) {
            return plain(op::kDecrementConditionTrue);
        }
        return {op::kDecrementExpired, op::kDecrementBranchTaken, true, 0, 0, true};
    }
    if (between(id, M68K_INS_ST, M68K_INS_SLE)) {
        return single(op::kSetRegister, op::kSetMemory, first, false);
    }
    if (between(id, M68K_INS_TRAPT, M68K_INS_TRAPLE) || id == M68K_INS_TRAPV) {
        // The trap not taken; taken, it is an exception like TRAP.
        return {op::kNoOperation, op::kTrap, true, 1, 2, true};
    }
    switch (id) {
        case M68K_INS_MOVE:
        case M68K_INS_MOVEA:
            return move(first, second);
        case M68K_INS_MOVEQ:
            return plain(op::kMoveQuick);
        case M68K_INS_ADD:
        case M68K_INS_SUB:
        case M68K_INS_AND:
        case M68K_INS_OR:
        case M68K_INS_EOR:
        case M68K_INS_CMP:
        case M68K_INS_ADDA:
        case M68K_INS_SUBA:
        case M68K_INS_CMPA:
            return arithmetic(id, first, second);
        case M68K_INS_ADDI:
        case M68K_INS_SUBI:
        case M68K_INS_ANDI:
        case M68K_INS_ORI:
        case M68K_INS_EORI:
        case M68K_INS_CMPI:
            return immediate(id, is_long(detail), second);
        case M68K_INS_ADDQ:
        case M68K_INS_SUBQ:
            return quick(second);
        case M68K_INS_NEG:
        case M68K_INS_NEGX:
        case M68K_INS_NOT:
        case M68K_INS_NBCD:
        case M68K_INS_TAS:
            return single(op::kSingleRegister, op::kSingleMemory, first, true);
        case M68K_INS_CLR:
            return single(op::kSingleRegister, op::kClearMemory, first, false);
        case M68K_INS_TST:
            return plain(op::kTest + fetch_effective_address(first.kind),
                         memory(first.kind) + pointer(first.kind));
        case M68K_INS_SWAP:
            return plain(op::kSwap);
        case M68K_INS_EXT:
        case M68K_INS_EXTB:
            return plain(op::kExtend);
        case M68K_INS_EXG:
            return plain(op::kExchange);
        case M68K_INS_MULS:
        case M68K_INS_MULU:
        case M68K_INS_DIVS:
        case M68K_INS_DIVU:
        case M68K_INS_DIVSL:
        case M68K_INS_DIVUL:
            return multiply_divide(id, detail, first);
        case M68K_INS_ASL:
        case M68K_INS_ASR:
        case M68K_INS_LSL:
        case M68K_INS_LSR:
        case M68K_INS_ROL:
        case M68K_INS_ROR:
        case M68K_INS_ROXL:
        case M68K_INS_ROXR:
            return shift(id, operands);
        case M68K_INS_BTST:
        case M68K_INS_BSET:
        case M68K_INS_BCLR:
        case M68K_INS_BCHG:
            return bit(id, first, second);
        case M68K_INS_BFCHG:
        case M68K_INS_BFCLR:
        case M68K_INS_BFEXTS:
        case M68K_INS_BFEXTU:
        case M68K_INS_BFFFO:
        case M68K_INS_BFINS:
        case M68K_INS_BFSET:
        case M68K_INS_BFTST:
            return bit_field(id, operands);
        case M68K_INS_BRA:
            return jump(op::kBranchAlways);
        case M68K_INS_BSR:
            return jump(op::kBranchSubroutine, 0, 1);
        case M68K_INS_JMP:
            return jump(op::kJump + address_only(first.kind), pointer(first.kind));
        case M68K_INS_JSR:
            return jump(op::kJumpSubroutine + address_only(first.kind), pointer(first.kind), 1);
        case M68K_INS_RTS:
        case M68K_INS_RTD:
            return jump(op::kReturn, 1);
        case M68K_INS_RTR:
            return jump(op::kReturn + Row{{3, 4, 4}, Provenance::kEstimated}, 2);
        case M68K_INS_RTE:
            return jump(op::kReturnFromException, 2);
        case M68K_INS_LEA:
            return plain(op::kLoadAddress + address_only(first.kind), pointer(first.kind));
        case M68K_INS_PEA:
            return plain(op::kPushAddress + address_only(first.kind), pointer(first.kind), 1);
        case M68K_INS_LINK:
            return plain(is_long(detail) ? op::kLinkLong : op::kLink, 0, 1);
        case M68K_INS_UNLK:
            return plain(op::kUnlink, 1);
        case M68K_INS_MOVEM:
            return move_multiple(detail, operands);
        case M68K_INS_TRAP:
        case M68K_INS_ILLEGAL:
        case M68K_INS_BKPT:
            return jump(op::kTrap, 1, 2);
        case M68K_INS_CHK:
            return {op::kCheck + fetch_effective_address(first.kind), op::kTrap, true,
                    memory(first.kind) + pointer(first.kind),         0,         true};
        case M68K_INS_CHK2:
        case M68K_INS_CMP2:
            return plain(op::kCheck + fetch_immediate_effective_address(first.kind, false),
                         2 * memory(first.kind) + pointer(first.kind));
        case M68K_INS_NOP:
            return plain(op::kNoOperation);
        case M68K_INS_STOP:
        case M68K_INS_MOVEC:
        case M68K_INS_RESET:
            return plain(op::kStatusWrite);
        case M68K_INS_ABCD:
        case M68K_INS_SBCD:
        case M68K_INS_ADDX:
        case M68K_INS_SUBX:
            return first.kind == EaKind::kPreDecrement ? plain(op::kExtendedMemory, 2, 1)
                                                       : plain(op::kExtendedRegister);
        case M68K_INS_CMPM:
            return plain(op::kCompareMemory, 2);
        case M68K_INS_MOVEP:
            return plain(op::kExtendedMemory, first.kind == EaKind::kDataRegister ? 0 : 4,
                         first.kind == EaKind::kDataRegister ? 4 : 0);
        case M68K_INS_CAS:
            return plain(
                op::kExtendedMemory + fetch_immediate_effective_address(second.kind, false), 1, 1);
        default:
            return unknown();
    }
}

InstructionCost finish(const Rule& rule) {
    InstructionCost cost;
    cost.cycles = rule.fallthrough.cycles;
    cost.taken = rule.taken.cycles;
    cost.transfers_control = rule.transfers_control;
    cost.reads = static_cast<std::uint8_t>(rule.reads);
    cost.writes = static_cast<std::uint8_t>(rule.writes);
    cost.provenance = weakest(rule.fallthrough.provenance, rule.taken.provenance);
    cost.known = rule.known;
    return cost;
}

}  // namespace

CycleModel::CycleModel() {
    if (cs_open(CS_ARCH_M68K, CS_MODE_M68K_020, &handle_) != CS_ERR_OK) {
        throw std::runtime_error("Capstone: cannot open the M68K (68020) disassembler");
    }
    cs_option(handle_, CS_OPT_DETAIL, CS_OPT_ON);
    instruction_ = cs_malloc(handle_);
    if (instruction_ == nullptr) {
        cs_close(&handle_);
        throw std::runtime_error("Capstone: cannot allocate an instruction");
    }
}

CycleModel::~CycleModel() {
    cs_free(instruction_, 1);
    cs_close(&handle_);
}

InstructionCost CycleModel::cost(std::span<const std::uint8_t> code, std::uint32_t address,
                                 unsigned& length) {
    const std::uint8_t* bytes = code.data();
    std::size_t size = code.size();
    std::uint64_t at = address;
    if (size < 2 || !cs_disasm_iter(handle_, &bytes, &size, &at, instruction_)) {
        length = 2;
        return finish(unknown());
    }
    length = instruction_->size;
    const std::span<const std::uint8_t> own = code.first(length);
    const cs_m68k& detail = instruction_->detail->m68k;
    if (is_fpu_instruction(word_at(own, 0))) {
        return fpu_instruction_cost(own, detail);
    }
    const unsigned id = instruction_->id;
    return finish(
        integer_rule(id, detail, decode_operands(detail, own, immediate_bytes(id, detail))));
}

}  // namespace mitpar::emulated

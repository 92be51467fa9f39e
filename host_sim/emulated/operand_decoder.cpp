#include "host_sim/emulated/operand_decoder.hpp"

namespace mitpar::emulated {

using mc68020::EaKind;

std::uint16_t word_at(std::span<const std::uint8_t> code, unsigned offset) {
    if (offset + 1 >= code.size()) {
        return 0;
    }
    return static_cast<std::uint16_t>((code[offset] << 8) | code[offset + 1]);
}

namespace {

// Extension words that follow the opcode word before any operand's extension: the
// coprocessor command word (cpGEN, cpScc, cpDBcc, cpTRAPcc), MOVEM's register mask, the
// second word of MULS.L/MULU.L/DIVS.L/DIVU.L, of the bit-field instructions, of CAS,
// CHK2, CMP2, CALLM and of MOVES (MC68020 User's Manual, section 3's encodings).
unsigned fixed_extension_bytes(std::uint16_t opword) {
    if ((opword & 0xF000) == 0xF000) {
        const unsigned type = (opword >> 6) & 7;
        return type == 0 || type == 1 ? 2 : 0;
    }
    const bool movem = (opword & 0xFB80) == 0x4880 && (opword & 0x0038) != 0;
    const bool long_multiply_divide = (opword & 0xFF80) == 0x4C00;
    const bool bit_field = (opword & 0xF8C0) == 0xE8C0;
    const bool two_word_group_0 = (opword & 0xF1C0) == 0x00C0 || (opword & 0xFF00) == 0x0E00;
    return movem || long_multiply_divide || bit_field || two_word_group_0 ? 2 : 0;
}

unsigned displacement_bytes(unsigned size_field) {
    // 00 reserved, 01 null, 10 word, 11 long.
    return size_field == 2 ? 2 : size_field == 3 ? 4 : 0;
}

// A full-format extension word at `offset`: its kind and the extension's length.
EaKind full_format(std::span<const std::uint8_t> code, unsigned offset, unsigned& bytes,
                   bool& guessed) {
    const std::uint16_t extension = word_at(code, offset);
    if ((extension & 0x0100) == 0) {
        guessed = true;
        bytes = 4;
        return EaKind::kFullWordDisplacement;
    }
    const unsigned base = displacement_bytes((extension >> 4) & 3);
    const unsigned indirect = extension & 7;
    const unsigned outer = indirect == 0 ? 0 : displacement_bytes(indirect & 3);
    bytes = 2 + base + outer;
    if (indirect != 0) {
        return EaKind::kMemoryIndirect;
    }
    return base == 0   ? EaKind::kFullNoDisplacement
           : base == 2 ? EaKind::kFullWordDisplacement
                       : EaKind::kFullLongDisplacement;
}

DecodedOperand register_operand(m68k_reg reg) {
    DecodedOperand decoded;
    if (reg >= M68K_REG_D0 && reg <= M68K_REG_D7) {
        decoded.kind = EaKind::kDataRegister;
    } else if (reg >= M68K_REG_A0 && reg <= M68K_REG_A7) {
        decoded.kind = EaKind::kAddressRegister;
    } else if (reg >= M68K_REG_FP0 && reg <= M68K_REG_FP7) {
        decoded.floating_point_register = true;
    } else if (reg != M68K_REG_INVALID) {
        decoded.special_register = true;
    }
    return decoded;
}

}  // namespace

DecodedOperands decode_operands(const cs_m68k& detail, std::span<const std::uint8_t> code,
                                unsigned immediate_bytes) {
    DecodedOperands decoded;
    decoded.count = detail.op_count;
    unsigned offset = 2 + fixed_extension_bytes(word_at(code, 0));
    for (unsigned i = 0; i < detail.op_count && i < M68K_OPERAND_COUNT; ++i) {
        const cs_m68k_op& op = detail.operands[i];
        DecodedOperand& out = decoded.operand[i];
        unsigned bytes = 0;
        switch (op.address_mode) {
            case M68K_AM_NONE:
                if (op.type == M68K_OP_REG) {
                    out = register_operand(op.reg);
                }
                break;
            case M68K_AM_REG_DIRECT_DATA:
                out.kind = EaKind::kDataRegister;
                break;
            case M68K_AM_REG_DIRECT_ADDR:
                out.kind = EaKind::kAddressRegister;
                break;
            case M68K_AM_REGI_ADDR:
                out.kind = EaKind::kIndirect;
                break;
            case M68K_AM_REGI_ADDR_POST_INC:
                out.kind = EaKind::kPostIncrement;
                break;
            case M68K_AM_REGI_ADDR_PRE_DEC:
                out.kind = EaKind::kPreDecrement;
                break;
            case M68K_AM_REGI_ADDR_DISP:
            case M68K_AM_PCI_DISP:
                out.kind = EaKind::kDisplacement;
                bytes = 2;
                break;
            case M68K_AM_AREGI_INDEX_8_BIT_DISP:
            case M68K_AM_PCI_INDEX_8_BIT_DISP:
                out.kind = EaKind::kBriefIndex;
                bytes = 2;
                break;
            case M68K_AM_AREGI_INDEX_BASE_DISP:
            case M68K_AM_MEMI_POST_INDEX:
            case M68K_AM_MEMI_PRE_INDEX:
            case M68K_AM_PCI_INDEX_BASE_DISP:
            case M68K_AM_PC_MEMI_POST_INDEX:
            case M68K_AM_PC_MEMI_PRE_INDEX:
                out.kind = full_format(code, offset, bytes, out.guessed);
                break;
            case M68K_AM_ABSOLUTE_DATA_SHORT:
                out.kind = EaKind::kAbsoluteShort;
                bytes = 2;
                break;
            case M68K_AM_ABSOLUTE_DATA_LONG:
                out.kind = EaKind::kAbsoluteLong;
                bytes = 4;
                break;
            case M68K_AM_IMMEDIATE:
                if (immediate_bytes != 0) {
                    out.kind = immediate_bytes <= 2 ? EaKind::kImmediate : EaKind::kImmediateLong;
                    bytes = immediate_bytes;
                }
                break;
            case M68K_AM_BRANCH_DISPLACEMENT:
                break;
        }
        offset += bytes;
    }
    return decoded;
}

}  // namespace mitpar::emulated

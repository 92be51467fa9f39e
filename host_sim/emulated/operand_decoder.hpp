// The addressing modes of one decoded instruction's operands, in the timing tables'
// terms (mc68020::EaKind). Capstone names the mode; the full-format extension word (which
// decides between the manual's (B), (d16,B), (d32,B) and memory-indirect rows) is read
// from the code, after the opcode word, the instruction's fixed extension words and the
// extensions of the operands before it.
#pragma once

#include <capstone/capstone.h>

#include <cstdint>
#include <span>

#include "host_sim/emulated/mc68020_timing.hpp"

namespace mitpar::emulated {

struct DecodedOperand {
    mc68020::EaKind kind = mc68020::EaKind::kNone;
    // A register operand that is neither a data nor an address register (SR, CCR, USP,
    // a control register, FPCR...).
    bool special_register = false;
    bool floating_point_register = false;
    // The extension word of a full-format mode could not be read where it was expected;
    // the kind is then the (d16,B) row.
    bool guessed = false;
};

struct DecodedOperands {
    DecodedOperand operand[M68K_OPERAND_COUNT];
    unsigned count = 0;
};

std::uint16_t word_at(std::span<const std::uint8_t> code, unsigned offset);

// `immediate_bytes`: the size of an immediate operand's extension (0 for an immediate
// held in the opcode word, as MOVEQ, ADDQ, SUBQ, shifts, TRAP have).
DecodedOperands decode_operands(const cs_m68k& detail, std::span<const std::uint8_t> code,
                                unsigned immediate_bytes);

}  // namespace mitpar::emulated

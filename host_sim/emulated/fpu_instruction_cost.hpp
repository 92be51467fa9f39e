// The cost of an MC68881 instruction (coprocessor 1 of the F-line), decoded from its
// opcode and command words (MC68881 User's Manual, section 4's encodings) with the
// effective-address operand's mode from Capstone.
#pragma once

#include <capstone/capstone.h>

#include <cstdint>
#include <span>

#include "host_sim/emulated/cycle_model.hpp"

namespace mitpar::emulated {

constexpr bool is_fpu_instruction(std::uint16_t opword) {
    return (opword & 0xFE00) == 0xF200;
}

InstructionCost fpu_instruction_cost(std::span<const std::uint8_t> code, const cs_m68k& detail);

}  // namespace mitpar::emulated

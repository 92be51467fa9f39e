// The clock cost of one 68020 instruction, decoded with Capstone (CS_MODE_M68K_020,
// details on) for its operands' addressing modes and timed with the manual's tables
// (mc68020_timing.hpp, mc68881_timing.hpp). Floating-point instructions are decoded from
// their command word here, where Capstone 4 misnames some (FBcc conditions, FMOVEM of
// control registers).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "host_sim/emulated/cycles.hpp"

using csh = std::size_t;  // as capstone.h declares it
struct cs_insn;

namespace mitpar::emulated {

struct InstructionCost {
    Cycles cycles;  // execution goes on with the next instruction
    Cycles taken;   // the instruction transferred control (equal to cycles if it cannot)
    bool transfers_control = false;  // a branch, jump, call, return or trap
    // Data accesses on the bus, in 32-bit transfers (a double is two, an extended three),
    // instruction fetches not counted: what wait states are charged on.
    std::uint8_t reads = 0;
    std::uint8_t writes = 0;
    Provenance provenance = Provenance::kManual;
    bool known = true;  // Capstone decoded it and the model has a rule for it
};

class CycleModel {
  public:
    // Throws std::runtime_error if Capstone cannot be opened for the 68020.
    CycleModel();
    ~CycleModel();
    CycleModel(const CycleModel&) = delete;
    CycleModel& operator=(const CycleModel&) = delete;

    // The cost of the instruction at the start of `code` (fetched from `address`), and its
    // length in bytes. An undecodable instruction costs op::kUnknown, has length 2 (one
    // opcode word) and known == false.
    InstructionCost cost(std::span<const std::uint8_t> code, std::uint32_t address,
                         unsigned& length);

  private:
    csh handle_ = 0;
    cs_insn* instruction_ = nullptr;
};

}  // namespace mitpar::emulated

// What the cycle-model tests share: the cost of one whole instruction, and its three
// clock counts checked at once.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "host_sim/emulated/cycle_model.hpp"

namespace mitpar::emulated::testing {

// The cost of the one instruction in `code`, which must be all of it.
inline InstructionCost whole_instruction_cost(CycleModel& model, std::vector<std::uint8_t> code) {
    unsigned length = 0;
    const InstructionCost cost = model.cost(code, 0x10000, length);
    EXPECT_EQ(length, code.size()) << "the instruction's length";
    return cost;
}

inline void expect_cycles(const Cycles& actual, std::uint32_t best, std::uint32_t cache,
                          std::uint32_t worst) {
    EXPECT_EQ(actual.best, best);
    EXPECT_EQ(actual.cache, cache);
    EXPECT_EQ(actual.worst, worst);
}

}  // namespace mitpar::emulated::testing

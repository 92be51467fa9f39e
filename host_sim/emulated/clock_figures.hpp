// Runs of a piece of image code and what they took on the emulated CPU: clocks (the cache
// case the CPU's time runs on) and instructions, in total and at the longest run.
#pragma once

#include <algorithm>
#include <cstdint>

namespace mitpar::emulated {

struct ClockFigures {
    std::uint32_t runs = 0;
    std::uint64_t clocks = 0;  // over every run
    std::uint64_t max_clocks = 0;
    std::uint64_t instructions = 0;  // over every run
    std::uint64_t max_instructions = 0;

    void add(std::uint64_t run_clocks, std::uint64_t run_instructions) {
        ++runs;
        clocks += run_clocks;
        instructions += run_instructions;
        max_clocks = std::max(max_clocks, run_clocks);
        max_instructions = std::max(max_instructions, run_instructions);
    }
    void add(const ClockFigures& other) {
        runs += other.runs;
        clocks += other.clocks;
        instructions += other.instructions;
        max_clocks = std::max(max_clocks, other.max_clocks);
        max_instructions = std::max(max_instructions, other.max_instructions);
    }
    double mean_clocks() const { return runs == 0 ? 0.0 : static_cast<double>(clocks) / runs; }
    double mean_instructions() const {
        return runs == 0 ? 0.0 : static_cast<double>(instructions) / runs;
    }
};

}  // namespace mitpar::emulated

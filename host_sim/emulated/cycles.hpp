// Clock counts of the 68020 at its three documented cases. The MC68020 User's Manual
// (section 11, "Instruction Execution Timing") gives every time three ways: best case
// (the instruction overlaps the ones around it and its prefetches are already done),
// cache case (the instruction is in the on-chip instruction cache, no overlap) and worst
// case (no cache hit, no overlap, every prefetch a bus cycle). All three assume zero-wait
// memory: three-clock bus cycles on a 32-bit port. Wait states are charged on top, per
// access, by whoever knows the address (memory_wait_states.hpp).
#pragma once

#include <cstdint>

namespace mitpar::emulated {

struct Cycles {
    std::uint32_t best = 0;
    std::uint32_t cache = 0;
    std::uint32_t worst = 0;

    constexpr Cycles& operator+=(const Cycles& other) {
        best += other.best;
        cache += other.cache;
        worst += other.worst;
        return *this;
    }
    friend constexpr Cycles operator+(Cycles a, const Cycles& b) { return a += b; }
    friend constexpr bool operator==(const Cycles&, const Cycles&) = default;
};

// Where a figure comes from, weakest last: a cost built from several figures carries the
// weakest of them, so a caller can tell a manual figure from a guess.
enum class Provenance : std::uint8_t {
    kManual,     // a row of the manual's tables
    kComposed,   // the sum of manual rows, as the manual's own method adds them
    kEstimated,  // no row at hand: the nearest documented class, reasoning at the figure
};

constexpr Provenance weakest(Provenance a, Provenance b) {
    return a > b ? a : b;
}

}  // namespace mitpar::emulated

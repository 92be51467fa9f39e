// The device models' time bases in the host's cage, and how fast the JR3 interface
// model hands the port its words.
#pragma once

#include <cstdint>

#include "board/mvme340/board_table.hpp"

namespace mitpar::engine {

// The JR3 interface hands the port each scan as fast as the port takes it: its first
// word at the plant step, each next one as soon as the read of the last frees the latch
// (a PI/T word interval of 0), so the port ISR takes a whole scan in one interrupt.
inline constexpr std::uint64_t kJr3WordIntervalClocks = 0;

// The PI/T counts its CLK; the DT1401 model counts microseconds.
inline constexpr std::uint64_t kNanosecondsPerPitClock =
    1'000'000'000 / board::mvme340::kPitClockHz;
static_assert(kNanosecondsPerPitClock * board::mvme340::kPitClockHz == 1'000'000'000,
              "the PI/T clock must be a whole number of nanoseconds");
inline constexpr std::uint64_t kNanosecondsPerDt1401Tick = 1'000;

}  // namespace mitpar::engine

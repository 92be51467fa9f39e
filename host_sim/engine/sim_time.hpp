// Simulated time: integer nanoseconds from the start of a run. Only the scheduler moves
// it; nothing on the host reads a wall clock.
#pragma once

#include <cstdint>

namespace mitpar::engine {

using SimTime = std::uint64_t;  // ns

inline constexpr SimTime kMicrosecond = 1'000;
inline constexpr SimTime kMillisecond = 1'000'000;
inline constexpr SimTime kSecond = 1'000'000'000;
inline constexpr SimTime kNever = ~SimTime{0};

}  // namespace mitpar::engine

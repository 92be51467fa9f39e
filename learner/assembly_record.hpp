#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "learner/metrics.hpp"
#include "learner/state_space.hpp"

namespace mitpar::learner {

inline constexpr std::size_t kMaxBranchPoints = 64;

// One branch point of an assembly (data_for_this_assembly[] of Appendix D, plus the Θ
// side the next layers log).
struct BranchPoint {
    StateKey key;
    std::int32_t net_x = 0;      // signed X increments left in place there (the "move")
    std::int32_t net_theta = 0;  // signed Θ increments left in place there
    std::int8_t first_x_direction = 0;
    std::int8_t theta_direction_first_x = 0;   // Θ tried first under the first X direction
    std::int8_t theta_direction_second_x = 0;  // Θ tried first under the second X direction
    bool known = false;                        // the state was in the table
    bool bold = false;                         // a Test10 bold move was made
};

// What one assembly leaves behind. Points beyond kMaxBranchPoints are counted in
// `dropped` and still enter total_net_x, so the distances of the stored points stay exact.
struct AssemblyRecord {
    std::array<BranchPoint, kMaxBranchPoints> points{};
    std::uint32_t count = 0;
    std::uint32_t dropped = 0;
    std::int32_t total_net_x = 0;  // final - initial X, increments (sum_of_x_moves)
    AssemblyMetrics metrics;
};

}  // namespace mitpar::learner

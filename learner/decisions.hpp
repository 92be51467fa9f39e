#pragma once

#include <cstdint>

#include "learner/config.hpp"
#include "learner/random.hpp"
#include "learner/state_table.hpp"

namespace mitpar::learner {

// The saved distances in use: slots 0..visits-1 while fewer than ten visits, then all
// ten. Appendix D best_move divides the ten-move sum by number_of_visits instead of by
// ten once a state has more than ten visits (slip; the sign survives, the size does not).
std::uint32_t saved_distances(const StateEntry& entry);
// Their sum, exact in 32 bits (at most ten int16 values).
std::int32_t distance_sum(const StateEntry& entry);
// Their mean (0 for none): the sum over the count, as a double.
double mean_distance(const StateEntry& entry);

struct MoveAdvice {
    bool known = false;             // the state is in the table
    int direction = 1;              // first X direction, +1 or -1
    std::int32_t distance_sum = 0;  // of the saved distances (0 for a new state)
    std::uint32_t distances = 0;    // how many there are (0 for a new state)

    // The mean saved distance, X increments (0 for a new state).
    double mean() const;
};

// Appendix D best_move: the sign of the mean for a known state (a zero mean gives +1, as
// the thesis' ">= 0.0"), a random direction for a new one. Draws from `random` only for a
// new state. The mean's sign is the sum's, so the decision is integer work (no 68881
// operation); the mean itself is only formed where its size is needed (mean()).
MoveAdvice best_move(const StateTable& table, const StateKey& key, Random& random);

// Test10 bold move: the whole stored mean correction at once, rounded to whole X
// increments, with the coupled Θ (bold_theta_per_x per inch of X) in whole Θ increments.
struct BoldCorrection {
    std::int32_t x_increments = 0;
    std::int32_t theta_increments = 0;
};

BoldCorrection bold_correction(double mean, const LearnerConfig& config);

}  // namespace mitpar::learner

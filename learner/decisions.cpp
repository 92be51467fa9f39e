#include "learner/decisions.hpp"

// <math.h>, not <cmath>: with newlib on m68k, libstdc++ leaves the C99 additions
// (lround, round, hypot, ...) out of std::, so firmware calls the C functions.
#include <math.h>

namespace mitpar::learner {

double mean_distance(const StateEntry& entry) {
    const std::uint32_t used = entry.visits < kSavedMoves ? entry.visits : kSavedMoves;
    if (used == 0) {
        return 0.0;
    }
    double sum = 0.0;
    for (std::uint32_t i = 0; i < used; ++i) {
        sum += entry.distance[i];
    }
    return sum / static_cast<double>(used);
}

MoveAdvice best_move(const StateTable& table, const StateKey& key, Random& random) {
    MoveAdvice advice;
    const StateEntry* entry = table.find(key);
    if (entry == nullptr) {
        advice.direction = random.plus_or_minus_one();
        return advice;
    }
    advice.known = true;
    advice.mean = mean_distance(*entry);
    advice.direction = advice.mean >= 0.0 ? 1 : -1;
    return advice;
}

BoldCorrection bold_correction(double mean, const LearnerConfig& config) {
    BoldCorrection c;
    c.x_increments = static_cast<std::int32_t>(::lround(mean));
    const double theta =
        static_cast<double>(c.x_increments) * config.increment_x * config.bold_theta_per_x;
    c.theta_increments = static_cast<std::int32_t>(::lround(theta / config.increment_theta));
    return c;
}

}  // namespace mitpar::learner

#include "learner/decisions.hpp"

// <math.h>, not <cmath>: with newlib on m68k, libstdc++ leaves the C99 additions
// (lround, round, hypot, ...) out of std::, so firmware calls the C functions.
#include <math.h>

namespace mitpar::learner {

std::uint32_t saved_distances(const StateEntry& entry) {
    return entry.visits < kSavedMoves ? entry.visits : static_cast<std::uint32_t>(kSavedMoves);
}

std::int32_t distance_sum(const StateEntry& entry) {
    const std::uint32_t used = saved_distances(entry);
    std::int32_t sum = 0;
    for (std::uint32_t i = 0; i < used; ++i) {
        sum += entry.distance[i];
    }
    return sum;
}

namespace {

// A sum of whole numbers under 2^53 is exact in a double, so this is the mean of the
// distances added one by one in double precision, to the last bit.
double mean_of(std::int32_t sum, std::uint32_t count) {
    return count == 0 ? 0.0 : static_cast<double>(sum) / static_cast<double>(count);
}

}  // namespace

double mean_distance(const StateEntry& entry) {
    return mean_of(distance_sum(entry), saved_distances(entry));
}

double MoveAdvice::mean() const {
    return mean_of(distance_sum, distances);
}

MoveAdvice best_move(const StateTable& table, const StateKey& key, Random& random) {
    MoveAdvice advice;
    const StateEntry* entry = table.find(key);
    if (entry == nullptr) {
        advice.direction = random.plus_or_minus_one();
        return advice;
    }
    advice.known = true;
    advice.distance_sum = distance_sum(*entry);
    advice.distances = saved_distances(*entry);
    advice.direction = advice.distance_sum >= 0 ? 1 : -1;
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

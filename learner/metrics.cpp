#include "learner/metrics.hpp"

namespace mitpar::learner {

const char* reason_name(Reason reason) {
    switch (reason) {
        case Reason::kNone:
            return "none";
        case Reason::kReachedBottom:
            return "reached bottom";
        case Reason::kSearchExhausted:
            return "search tree exhausted";
        case Reason::kMoveLimit:
            return "move limit at a branch point";
        case Reason::kInvalidMeasurement:
            return "invalid measurement";
        case Reason::kInvalidConfig:
            return "invalid configuration";
        case Reason::kAborted:
            return "aborted";
    }
    return "unknown";
}

std::size_t learning_assemblies(std::span<const AssemblyMetrics> series) {
    std::size_t n = 0;
    for (const AssemblyMetrics& m : series) {
        n += is_zero_move(m) ? 0 : 1;
    }
    return n;
}

bool performance_window(std::span<const AssemblyMetrics> series, std::size_t n,
                        PerformanceWindow* out, std::size_t window) {
    if (window == 0) {
        return false;
    }
    std::size_t counted = 0;
    std::size_t in_window = 0;
    std::uint64_t necessary = 0, made = 0, fresh = 0, visited = 0;
    PerformanceWindow w;
    for (std::size_t i = 0; i < series.size() && in_window < window; ++i) {
        const AssemblyMetrics& m = series[i];
        if (is_zero_move(m)) {
            continue;
        }
        if (counted++ < n) {
            continue;
        }
        if (in_window++ == 0) {
            w.first = i;
        }
        w.last = i;
        necessary += m.necessary_x_moves;
        made += m.total_x_moves;
        fresh += m.new_states;
        visited += m.states_visited;
    }
    if (in_window < window) {
        return false;
    }
    w.pi1_valid = made != 0;
    w.pi2_valid = visited != 0;
    w.pi1 = w.pi1_valid ? static_cast<double>(necessary) / static_cast<double>(made) : 0.0;
    w.pi2 = w.pi2_valid ? static_cast<double>(fresh) / static_cast<double>(visited) : 0.0;
    *out = w;
    return true;
}

}  // namespace mitpar::learner

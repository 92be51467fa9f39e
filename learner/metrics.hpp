#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace mitpar::learner {

enum class Outcome : std::uint8_t { kInProgress, kSuccess, kFailure };

enum class Reason : std::uint8_t {
    kNone,
    kReachedBottom,       // success: Z within the Z error of the bottom and |Fz| > finish
    kSearchExhausted,     // the whole tree of Figure 2.6 searched, still over the limit
    kMoveLimit,           // max_moves_per_branch_point corrective moves at one branch point
    kInvalidMeasurement,  // a non-finite measurement
    kInvalidConfig,       // step() without a valid begin_assembly()
    kAborted,             // the caller stopped the assembly
};

const char* reason_name(Reason reason);

// Per assembly (the rows of Figure 4.5).
struct AssemblyMetrics {
    std::uint32_t necessary_x_moves = 0;  // |final - initial| X, in increments
    std::uint32_t total_x_moves = 0;      // every X increment moved, undos included
    std::uint32_t total_theta_moves = 0;  // every Θ increment moved, undos included
    std::uint32_t new_states = 0;         // branch points at a state not in the table
    std::uint32_t states_visited = 0;     // branch points (each visits one state)
    std::uint32_t branch_points = 0;
    Outcome outcome = Outcome::kInProgress;
    Reason reason = Reason::kNone;
};

// §4.2: zero-move assemblies (no corrective move was needed) are left out of the series.
inline bool is_zero_move(const AssemblyMetrics& m) {
    return m.branch_points == 0;
}

inline constexpr std::size_t kPerformanceWindow = 20;

// PI1 (eq. 4.1) and PI2 (eq. 4.2) over one window. The equations sum i = n..n+20 (21
// assemblies) but the text says "the next 20 assemblies, e.g. 17 through 36": 20 is used.
struct PerformanceWindow {
    double pi1 = 0.0;  // sum necessary X moves / sum X moves made
    double pi2 = 0.0;  // sum new states / sum states visited
    bool pi1_valid = false;
    bool pi2_valid = false;
    std::size_t first = 0;  // index in the series of the window's first assembly
    std::size_t last = 0;   // index of its last assembly
};

// Number of assemblies that count (not zero-move).
std::size_t learning_assemblies(std::span<const AssemblyMetrics> series);

// The window starting at the n-th counted assembly (0-based). False if fewer than
// `window` counted assemblies remain from n.
bool performance_window(std::span<const AssemblyMetrics> series, std::size_t n,
                        PerformanceWindow* out, std::size_t window = kPerformanceWindow);

}  // namespace mitpar::learner

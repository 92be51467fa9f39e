// When a move of the grip pose (X, Z, Tilt) is done, tick by tick: every pose axis's set
// point at its target and the axis at rest near it for a few ticks (in position); or every
// axis still inside a band a few counts wide for longer (held short by stiction or a
// contact); or neither for too long after the set points arrived (timed out). In counts
// (fixed_point.hpp): the tolerances are converted once, by configure(), so the check costs
// integer compares on every tick of a move.
#pragma once

#include <array>
#include <cstdint>

#include "firmware/servo/axis_config.hpp"
#include "firmware/servo/servo_status.hpp"
#include "firmware/servo/still_detector.hpp"

namespace mitpar::firmware::servo {

inline constexpr unsigned kPoseAxisCount = 3;
// The grip pose's axes (servo_image.hpp: grip X = X, grip Z = Z, grip Θ = Tilt).
inline constexpr std::array<unsigned, kPoseAxisCount> kPoseAxes = {
    hal::index_of(Axis::kX), hal::index_of(Axis::kZ), hal::index_of(Axis::kTilt)};

struct MoveDoneConfig {
    float position_in = 0.003f;    // |target - position| on X and Z
    float position_rad = 0.003f;   // on Tilt
    float rest_in_per_s = 0.02f;   // |velocity| on X and Z
    float rest_rad_per_s = 0.02f;  // on Tilt
    std::uint32_t ticks = 5;       // consecutive ticks both hold
    // Still this long short of the tolerance (stiction, contact) is done too: every axis's
    // position inside a band of a few counts, which a count of dither does not leave.
    std::uint32_t stalled_ticks = 50;
    // Wide enough for a count of dither either way, no wider: X 0.00075 in, Z 0.0024 in,
    // Tilt 0.0003 rad with the default encoders. Whole counts: a spread of more leaves it.
    std::int32_t still_band_counts = 3;
    // Neither after this long at the set point: done anyway, flagged kMoveTimedOut.
    std::uint32_t timeout_ticks = 2000;
};

// The per-axis tolerances of a MoveDoneConfig in the tick's units.
struct PoseTolerance {
    std::int32_t position_q8 = 0;  // |target - position|, Q8 counts
    std::int32_t rest_q16 = 0;     // |velocity|, Q16 counts per tick
};

struct MoveVerdict {
    bool done = false;
    bool in_position = false;
    bool timed_out = false;  // done only because it timed out (kMoveTimedOut)
};

class MoveDoneDetector {
  public:
    // Tolerances to counts with the axes' scales and the tick rate (floats, once).
    void configure(const MoveDoneConfig& config, const ServoConfig& servo);

    // A new move: nothing has arrived yet.
    void restart();

    // One tick of a move; `pose` is kPoseAxes' motions in that order.
    MoveVerdict update(const std::array<AxisMotion, kPoseAxisCount>& pose);

    const PoseTolerance& tolerance(unsigned pose_axis) const { return tolerance_[pose_axis]; }

  private:
    std::array<PoseTolerance, kPoseAxisCount> tolerance_{};
    std::array<StillDetector, kPoseAxisCount> still_{};
    std::uint32_t ticks_ = 0;
    std::uint32_t stalled_ticks_ = 0;
    std::uint32_t timeout_ticks_ = 0;
    std::uint32_t arrived_ticks_ = 0;
    std::uint32_t at_target_ticks_ = 0;
};

}  // namespace mitpar::firmware::servo

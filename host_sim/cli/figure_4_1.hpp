#pragma once
// The thesis' Figure 4.1: the state values it measured at the force limit, ten approaches
// with the hole at 1° and ten at 1.5° (Fx, Fz, Ft in lb and in·lb, their ΔF/ΔZ per inch of
// Z), for `mitpar-sim probe` to print beside its own.

#include <array>
#include <span>

namespace mitpar::sim {

using Figure41Row = std::array<double, 6>;  // Fx Fz Ft DFx/DZ DFz/DZ DFt/DZ

// The rows for a hole tilt of 1 or 1.5 degrees; empty for any other.
std::span<const Figure41Row> figure_4_1(double angle_deg);

}  // namespace mitpar::sim

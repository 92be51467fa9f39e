// The robot's servo axes: the one list the HAL, the messages, the servo image, the plant
// and the cage index by. A seventh axis is a new enumerator and name here plus the data
// that wires and tunes it (README, "Adding an axis"); every array sized by kAxisCount
// follows, and the cage's wiring table refuses to build until the axis is wired.
#pragma once

#include <cstdint>

namespace mitpar::hal {

enum class Axis : std::uint8_t { kX, kY, kZ, kSpin, kPan, kTilt };
inline constexpr unsigned kAxisCount = 6;

// Indexed by Axis: what consoles print and configuration files name.
inline constexpr const char* kAxisNames[] = {"X", "Y", "Z", "Spin", "Pan", "Tilt"};
static_assert(sizeof(kAxisNames) / sizeof(kAxisNames[0]) == kAxisCount, "every axis has a name");
static_assert(static_cast<unsigned>(Axis::kTilt) + 1 == kAxisCount,
              "kAxisCount counts the enumerators");

constexpr unsigned index_of(Axis axis) {
    return static_cast<unsigned>(axis);
}
constexpr Axis axis_at(unsigned index) {
    return static_cast<Axis>(index);
}
constexpr const char* name_of(Axis axis) {
    return kAxisNames[index_of(axis)];
}

}  // namespace mitpar::hal

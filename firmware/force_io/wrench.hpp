// The six JR3 components in sensor axes: forces in lb, moments in in·lb (JR3 units 0).
#pragma once

#include <array>
#include <cstddef>

namespace mitpar::firmware::force_io {

enum class Axis : std::size_t { kFx, kFy, kFz, kMx, kMy, kMz };

inline constexpr std::size_t kAxisCount = 6;

using Wrench = std::array<float, kAxisCount>;

constexpr std::size_t index(Axis axis) {
    return static_cast<std::size_t>(axis);
}

const char* axis_name(Axis axis);

}  // namespace mitpar::firmware::force_io

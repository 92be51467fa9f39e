// The six JR3 components in sensor axes: forces in lb, moments in in·lb (JR3 units 0).
#pragma once

#include <array>
#include <cstddef>

namespace mitpar::firmware::force_io {

enum class WrenchComponent : std::size_t { kFx, kFy, kFz, kMx, kMy, kMz };

inline constexpr std::size_t kWrenchComponents = 6;

using Wrench = std::array<float, kWrenchComponents>;

constexpr std::size_t index(WrenchComponent component) {
    return static_cast<std::size_t>(component);
}

const char* component_name(WrenchComponent component);

}  // namespace mitpar::firmware::force_io

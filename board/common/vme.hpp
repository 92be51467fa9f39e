// VMEbus address modifiers (VME64 numbering; MAME vme.h uses the same codes). Board
// tables name the space each board answers in with these.
#pragma once

#include <cstdint>

namespace mitpar::board::vme {

inline constexpr std::uint8_t kAmA16User = 0x29;
inline constexpr std::uint8_t kAmA16Supervisor = 0x2D;
inline constexpr std::uint8_t kAmA24UserData = 0x39;
inline constexpr std::uint8_t kAmA24SupervisorData = 0x3D;
inline constexpr std::uint8_t kAmA32UserData = 0x09;
inline constexpr std::uint8_t kAmA32SupervisorData = 0x0D;

inline constexpr std::uint32_t kA16Size = 0x10000;
inline constexpr std::uint32_t kA24Size = 0x1000000;

}  // namespace mitpar::board::vme

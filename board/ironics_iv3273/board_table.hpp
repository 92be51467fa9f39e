// Board facts for the Ironics IV-3273 system controller (slot 1: arbiter, SYSCLK,
// SYSRESET, the VMEbus timer that turns a stalled cycle into BERR).
//
// No IV-3273 manual was found in public sources. The register block is modelled on the
// Motorola MVME147 VMEchip (system-controller configuration, VMEbus timer, bus error
// status): 8-bit registers on odd bytes, as the VMEchip has them, in A16 short I/O.
// Everything below must be checked against the real manual; only this file changes.
#pragma once

#include <cstdint>

#include "board/common/byte_lane.hpp"
#include "board/common/vme.hpp"

namespace mitpar::board::iv3273 {

inline constexpr std::uint32_t kA16Address = 0xFE00;  // jumpered
inline constexpr std::uint8_t kAddressModifier = vme::kAmA16Supervisor;
inline constexpr std::uint32_t kWindowSize = 0x10;
inline constexpr ByteLane kLane{2, 1};

namespace reg {
inline constexpr unsigned kTimerControl = 0;  // bit 7 enable, bits 1-0 period select
inline constexpr unsigned kErrorStatus = 1;   // bit 0 time-out latched, bit 1 another (W1C)
inline constexpr unsigned kErrorAddress = 2;  // 2..5: A31..A0 of the first timed-out cycle
inline constexpr unsigned kErrorCycle = 6;    // bit 0: it was a write
inline constexpr unsigned kCount = 7;
}  // namespace reg
inline constexpr unsigned kErrorAddressBytes = 4;

inline constexpr std::uint8_t kTimerEnable = 0x80;
inline constexpr std::uint8_t kTimerPeriodMask = 0x03;
inline constexpr std::uint8_t kStatusTimedOut = 0x01;
inline constexpr std::uint8_t kStatusAnother = 0x02;
inline constexpr std::uint8_t kCycleWrite = 0x01;

// Time-out period for each period-select code, in microseconds.
inline constexpr std::uint32_t kTimeoutPeriodUs[] = {16, 64, 256, 1024};

// What the servo image asks for: long enough for the slowest slave (a D16 cycle to
// the DT boards is a few microseconds), short enough to stop a tick within budget.
inline constexpr std::uint32_t kDefaultTimeoutUs = 64;

struct Config {
    std::uint32_t base;  // as the CPU addresses the register block
};

}  // namespace mitpar::board::iv3273

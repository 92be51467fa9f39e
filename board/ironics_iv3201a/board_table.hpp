// Board facts for the Ironics IV-3201A (16 MHz MC68020 + MC68881, 1 MB DRAM).
//
// No IV-3201A manual was found (DESIGN.md §5). Every address and vector below is a
// choice for a comparable documented board and must be checked against the real
// manual; this file is the only place a user with that manual has to change.
//   - Console: modelled on an MC68681-class DUART (registers on odd bytes, channel A).
//   - Monitor: modelled on Motorola's 1xxBug (TRAP #15 services, LO/G download).
//   - Mailbox: modelled on the MVME136/147 location monitor (A16 write -> local IRQ).
//
// The memory-layout part is plain #defines so the linker script template and the
// start-up assembly read the same numbers as the C++ code.
#pragma once

// clang-format off
#define IV3201A_RAM_BASE          0x00000000  // local DRAM
#define IV3201A_RAM_SIZE          0x00100000  // 1 MB
#define IV3201A_MONITOR_SIZE      0x00010000  // low RAM kept for the ROM monitor's vectors and data
#define IV3201A_DPRAM_WINDOW_SIZE 0x00010000  // top of DRAM, reachable over VMEbus (shared channels)
#define IV3201A_STACK_SIZE        0x00004000  // supervisor stack, just below the DPRAM window
#define IV3201A_HEAP_SIZE         0x00002000  // newlib's initialisation-time allocations only
#define IV3201A_DUART_BASE        0xFFFE0000  // MC68681-class console DUART (assumed address)
// clang-format on

#if !defined(MITPAR_LINKER_SCRIPT) && !defined(__ASSEMBLER__)
#include <cstdint>

namespace mitpar::board::iv3201a {

inline constexpr std::uint32_t kRamBase = IV3201A_RAM_BASE;
inline constexpr std::uint32_t kRamSize = IV3201A_RAM_SIZE;
inline constexpr std::uint32_t kMonitorSize = IV3201A_MONITOR_SIZE;
inline constexpr std::uint32_t kDpramWindowSize = IV3201A_DPRAM_WINDOW_SIZE;
inline constexpr std::uint32_t kStackSize = IV3201A_STACK_SIZE;
inline constexpr std::uint32_t kDpramWindowBase = kRamBase + kRamSize - kDpramWindowSize;

// An image may use the RAM that the monitor, the DPRAM window and the stack leave.
inline constexpr std::uint32_t kImageBudget =
    kRamSize - kMonitorSize - kDpramWindowSize - kStackSize;

// MC68681-class DUART: register n sits at base + 2n + 1 (8-bit device on D7-D0).
inline constexpr std::uint32_t kDuartBase = IV3201A_DUART_BASE;
inline constexpr std::uint32_t kDuartRegisterStride = 2;
inline constexpr std::uint32_t kDuartRegisterOffset = 1;
inline constexpr std::uint32_t kConsoleBaud = 9600;

// 68020 vector numbers (vector address = VBR + 4 * number).
namespace vector {
inline constexpr unsigned kBusError = 2;
inline constexpr unsigned kAddressError = 3;
inline constexpr unsigned kIllegalInstruction = 4;
inline constexpr unsigned kLineF = 11;
inline constexpr unsigned kTrace = 9;
inline constexpr unsigned kSpurious = 24;
inline constexpr unsigned kAutovectorBase = 24;  // level n autovector = 24 + n
inline constexpr unsigned kTrapBase = 32;        // TRAP #n = 32 + n
inline constexpr unsigned kTrap15 = 47;
inline constexpr unsigned kCount = 256;
}  // namespace vector

// Vectors that stay the monitor's during bring-up, so a debugger still works on a
// downloaded image: bus error, trace, TRAP #14 (the assumed breakpoint trap) and the
// TRAP #15 system calls.
inline constexpr unsigned kMonitorVectors[] = {vector::kBusError, vector::kTrace,
                                               vector::kTrapBase + 14, vector::kTrap15};

// Motorola-Bug style TRAP #15 function codes.
inline constexpr std::uint16_t kMonitorReturn = 0x0063;  // .RETURN: back to the prompt

// Interrupt levels (assumed jumpering; 7 is the non-maskable abort switch).
namespace irq_level {
inline constexpr unsigned kServoTick = 6;  // MVME340 timer
inline constexpr unsigned kMailbox = 5;    // IV-3201A location monitor
inline constexpr unsigned kJr3Port = 4;    // MVME340 parallel port handshake
inline constexpr unsigned kConsole = 2;    // DUART (polled for now)
}  // namespace irq_level

}  // namespace mitpar::board::iv3201a
#endif

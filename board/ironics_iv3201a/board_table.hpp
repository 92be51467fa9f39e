// Board facts for the Ironics IV-3201A (16 MHz MC68020 + MC68881, 1 MB DRAM).
//
// No IV-3201A manual, driver or emulation was found in public sources. Every address
// and vector below is a choice for a comparable documented board and must be checked
// against the real manual; this file is the only place a user with that manual has to
// change.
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

#include "board/common/byte_lane.hpp"
#include "board/common/vme.hpp"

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
inline constexpr std::uint32_t kDuartWindowSize = 0x20;  // 16 registers
inline constexpr std::uint32_t kConsoleBaud = 9600;

// MC68681 register numbers (channel A) and the bits the console uses.
namespace duart {
inline constexpr ByteLane kLane{kDuartRegisterStride, kDuartRegisterOffset};
namespace reg {
inline constexpr unsigned kModeA = 0;          // MR1A, then MR2A after a pointer access
inline constexpr unsigned kStatusA = 1;        // read: SRA; write: CSRA (clock select)
inline constexpr unsigned kCommandA = 2;       // write: CRA
inline constexpr unsigned kDataA = 3;          // read: RBA; write: TBA
inline constexpr unsigned kAuxControl = 4;     // write: ACR
inline constexpr unsigned kInterruptMask = 5;  // write: IMR
}  // namespace reg
inline constexpr std::uint8_t kStatusRxReady = 0x01;
inline constexpr std::uint8_t kStatusTxReady = 0x04;
inline constexpr std::uint8_t kStatusTxEmpty = 0x08;
inline constexpr std::uint8_t kCommandEnableRx = 0x01;
inline constexpr std::uint8_t kCommandEnableTx = 0x04;
inline constexpr std::uint8_t kCommandResetModePointer = 0x10;
inline constexpr std::uint8_t kCommandResetReceiver = 0x20;
inline constexpr std::uint8_t kCommandResetTransmitter = 0x30;
inline constexpr std::uint8_t kCommandResetErrors = 0x40;
inline constexpr std::uint8_t kCommandMiscMask = 0x70;
inline constexpr std::uint8_t kMode1EightBitsNoParity = 0x13;
inline constexpr std::uint8_t kMode2OneStopBit = 0x07;
inline constexpr std::uint8_t kAuxBaudSet2 = 0x80;
inline constexpr std::uint8_t kClock9600Set2 = 0xBB;
}  // namespace duart

// The VMEbus as the 68020 sees it: each space through a local window (modelled on
// the Force CPU-20 local map, which puts A24 and A16 high in the 32-bit space).
inline constexpr std::uint32_t kVmeA24LocalBase = 0xFD000000;  // AM 0x3D, D16/D32
inline constexpr std::uint32_t kVmeA16LocalBase = 0xFFFF0000;  // AM 0x2D short I/O, D16
inline constexpr std::uint8_t kVmeA24Modifier = vme::kAmA24SupervisorData;
inline constexpr std::uint8_t kVmeA16Modifier = vme::kAmA16Supervisor;

constexpr std::uint32_t a16_local(std::uint32_t vme_address) {
    return kVmeA16LocalBase + (vme_address & (vme::kA16Size - 1));
}
constexpr std::uint32_t a24_local(std::uint32_t vme_address) {
    return kVmeA24LocalBase + (vme_address & (vme::kA24Size - 1));
}

// Location-monitor mailbox, modelled on the MVME136 MPCSR interrupt and the MVME147
// GCSR SIGLP (RTEMS shmsupp): a byte write by any master to a board's A16 mailbox
// address raises a local interrupt; a local write of 1 to the status bit clears it.
namespace mailbox {
inline constexpr std::uint32_t kLocalBase = 0xFFFB0000;  // local registers (MPCSR-like)
inline constexpr ByteLane kLane{2, 1};
namespace reg {
inline constexpr unsigned kControl = 0;  // bit 7 interrupt enable, bits 2-0 IRQ level
inline constexpr unsigned kStatus = 1;   // bit 0 doorbell pending, bit 1 rung again (W1C)
inline constexpr unsigned kVector = 2;   // vector supplied at interrupt acknowledge
inline constexpr unsigned kCount = 3;
}  // namespace reg
inline constexpr std::uint8_t kControlEnable = 0x80;
inline constexpr std::uint8_t kControlLevelMask = 0x07;
inline constexpr std::uint8_t kStatusPending = 0x01;
inline constexpr std::uint8_t kStatusRungAgain = 0x02;
inline constexpr std::uint8_t kRingValue = 0x80;  // what MVME136 nodes write

// The A16 window a board's mailbox answers in, at the address jumpered per board
// (board/cage/cage_table.hpp).
inline constexpr std::uint32_t kA16WindowSize = 0x10;
inline constexpr std::uint8_t kVector = 0x40;  // user vector 64
}  // namespace mailbox

// The DPRAM window (the top of each board's DRAM, see kDpramWindowBase) answers over
// VMEbus A24 for AM 0x39 and 0x3D alike (user and supervisor data, as the CMC ENP-10, a
// documented VME card with dual-ported RAM, maps its RAM), at a base jumpered per board
// (board/cage/cage_table.hpp).
namespace dpram {
inline constexpr std::uint8_t kAddressModifiers[] = {vme::kAmA24UserData,
                                                     vme::kAmA24SupervisorData};
}  // namespace dpram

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
// TRAP #15 system calls. The servo board reaches its safe state before the first three
// go on to the monitor (interrupts.hpp).
inline constexpr unsigned kMonitorVectors[] = {vector::kBusError, vector::kTrace,
                                               vector::kTrapBase + 14, vector::kTrap15};

// Motorola-Bug style TRAP #15 function codes.
inline constexpr std::uint16_t kMonitorReturn = 0x0063;  // .RETURN: back to the prompt

// Levels of the board's own interrupts, as its control registers are set (7 is the
// non-maskable abort switch).
namespace irq_level {
inline constexpr unsigned kMailbox = 5;  // IV-3201A location monitor
inline constexpr unsigned kConsole = 2;  // DUART (polled for now)
}  // namespace irq_level

}  // namespace mitpar::board::iv3201a
#endif

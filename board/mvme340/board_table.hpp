// Board facts for the Motorola MVME340A parallel interface/timer: the servo tick
// timer and the JR3 force-sensor port.
//
// No MVME340A manual was found in public sources; the one description found gives it
// "48 bits of I/O and three timers", which fits three MC68230 PI/Ts [inferred: each has
// 16 lines in ports A and B and one 24-bit timer]. The register map and bit fields below
// are the MC68230's, its 8-bit registers on the odd byte lane (register n at base + 2n
// + 1, as the Force CPU-1 trace shows). Base addresses, the PI/T clock and the JR3
// wiring are assumptions: check them against the real manual; only this file changes
// (which PI/T serves whom is the cage's: board/cage/cage_table.hpp).
#pragma once

#include <cstdint>

#include "board/common/byte_lane.hpp"
#include "board/common/vme.hpp"

namespace mitpar::board::mvme340 {

inline constexpr unsigned kPits = 3;
inline constexpr std::uint32_t kA16Address[kPits] = {0xA000, 0xA040, 0xA080};  // jumpered
inline constexpr std::uint8_t kAddressModifier = vme::kAmA16Supervisor;
inline constexpr std::uint32_t kWindowSize = 0x40;
inline constexpr ByteLane kLane{2, 1};

// MC68230 register numbers (RS5-RS1).
namespace reg {
inline constexpr unsigned kPgcr = 0x00;
inline constexpr unsigned kPsrr = 0x01;
inline constexpr unsigned kPaddr = 0x02;
inline constexpr unsigned kPbddr = 0x03;
inline constexpr unsigned kPcddr = 0x04;
inline constexpr unsigned kPivr = 0x05;
inline constexpr unsigned kPacr = 0x06;
inline constexpr unsigned kPbcr = 0x07;
inline constexpr unsigned kPadr = 0x08;
inline constexpr unsigned kPbdr = 0x09;
inline constexpr unsigned kPaar = 0x0A;
inline constexpr unsigned kPbar = 0x0B;
inline constexpr unsigned kPcdr = 0x0C;
inline constexpr unsigned kPsr = 0x0D;
inline constexpr unsigned kTcr = 0x10;
inline constexpr unsigned kTivr = 0x11;
inline constexpr unsigned kCprh = 0x13;
inline constexpr unsigned kCprm = 0x14;
inline constexpr unsigned kCprl = 0x15;
inline constexpr unsigned kCntrh = 0x17;
inline constexpr unsigned kCntrm = 0x18;
inline constexpr unsigned kCntrl = 0x19;
inline constexpr unsigned kTsr = 0x1A;
}  // namespace reg

inline constexpr std::uint8_t kResetVector = 0x0F;  // PIVR and TIVR after RESET

// PGCR: bits 7-6 port mode, 5 H34 enable, 4 H12 enable, 3-0 H4..H1 sense.
inline constexpr std::uint8_t kPgcrModeMask = 0xC0;
inline constexpr std::uint8_t kPgcrMode16Bit = 0x40;  // mode 1: unidirectional 16-bit
inline constexpr std::uint8_t kPgcrH34Enable = 0x20;
inline constexpr std::uint8_t kPgcrH12Enable = 0x10;
// PSRR bits 4-3 = 11: PC5 = PIRQ, PC6 = PIACK, i.e. vectored port interrupts [inferred
// layout, not checked against the MC68230 data sheet].
inline constexpr std::uint8_t kPsrrPirqPiack = 0x18;
// PACR/PBCR: bits 7-6 submode, 5-3 H2 (H4) control, 2 H2 interrupt enable,
// 1 H1 (H3) service request enable, 0 H1 (H3) status control.
inline constexpr std::uint8_t kPcrSubmodeMask = 0xC0;
inline constexpr std::uint8_t kPcrSubmode00 = 0x00;
inline constexpr std::uint8_t kPcrH2Mask = 0x38;
inline constexpr std::uint8_t kPcrH2Interlocked = 0x30;  // output, interlocked input handshake
inline constexpr std::uint8_t kPcrH2Pulsed = 0x38;
inline constexpr std::uint8_t kPcrH2InterruptEnable = 0x04;
inline constexpr std::uint8_t kPcrH1ServiceRequest = 0x02;
// PSR: bits 3-0 H4S..H1S status, 7-4 H4L..H1L levels.
inline constexpr std::uint8_t kPsrH1s = 0x01;
inline constexpr std::uint8_t kPsrH2s = 0x02;
inline constexpr std::uint8_t kPsrH3s = 0x04;
inline constexpr std::uint8_t kPsrH4s = 0x08;
inline constexpr std::uint8_t kPsrH1l = 0x10;
inline constexpr std::uint8_t kPsrH2l = 0x20;
// TCR: bits 7-5 TOUT/TIACK, 4 zero-detect control, 2-1 clock, 0 enable.
inline constexpr std::uint8_t kTcrToutMask = 0xE0;
inline constexpr std::uint8_t kTcrToutVectored = 0xA0;      // 101: IRQ on, PC7 = TIACK
inline constexpr std::uint8_t kTcrToutAutovectored = 0xE0;  // 111: IRQ on, PC7 port C
inline constexpr std::uint8_t kTcrRollOver = 0x10;          // 0: reload from CPR
inline constexpr std::uint8_t kTcrClockMask = 0x06;
inline constexpr std::uint8_t kTcrClockPrescaled = 0x00;  // CLK through the /32 prescaler
inline constexpr std::uint8_t kTcrClockGated = 0x02;      // same, TIN as run/halt gate
inline constexpr std::uint8_t kTcrEnable = 0x01;
inline constexpr std::uint8_t kTsrZeroDetect = 0x01;  // write 1 to clear (drops the IRQ)
inline constexpr std::uint32_t kPrescaler = 32;
inline constexpr std::uint32_t kCounterMax = 0xFFFFFF;
// The counter loads CPR on the first prescaled clock after enable and after each zero
// detect, so one period is CPR + 1 prescaled clocks (MAME 68230pit.cpp tick_clock).
inline constexpr std::uint32_t kClocksBeyondCpr = 1;

// The PI/T clock: MAME's CPU-20 assumes 32 MHz / 4 ("crystal not verified").
inline constexpr std::uint32_t kPitClockHz = 8'000'000;

// Interrupt levels each PI/T's requests are jumpered to on the backplane: its timer's
// and its ports'.
inline constexpr unsigned kTimerIrqLevel = 6;
inline constexpr unsigned kPortIrqLevel = 4;

// The servo tick timer's vector (TIVR), taken vectored.
inline constexpr std::uint8_t kTickVector = 0x48;  // user vector 72
inline constexpr bool kTickVectored = true;

// The JR3 port: a PI/T's ports A (high byte) and B (low byte) as one 16-bit input.
// The JR3 interface strobes H1 and waits on H2 (interlocked handshake); H1S in PSR
// says a word is latched; reading PADR then PBDR takes it. If the data sheet gives
// the 16-bit handshake to H3/H4 instead, change the three constants below.
inline constexpr std::uint8_t kJr3PortVector = 0x4C;  // user vector 76; PIVR low bits = source
inline constexpr unsigned kJr3HandshakeControl = reg::kPacr;
inline constexpr std::uint8_t kJr3WordStatus = kPsrH1s;
inline constexpr std::uint8_t kJr3HandshakeEnable = kPgcrH12Enable;

struct TickConfig {
    std::uint32_t base;  // as the CPU addresses the PI/T
    std::uint32_t clock_hz;
    std::uint8_t vector;
    bool vectored;
};

struct PortConfig {
    std::uint32_t base;
    std::uint8_t vector;
};

}  // namespace mitpar::board::mvme340

// How the MITPAR cage is populated, as the host simulates it: the wiring every board
// sees (board/cage/cage_table.hpp, shared with the boards' platforms), where interrupts
// go, and the models' time bases. Assumptions from the thesis' description of the cage
// (three IV-3201A, one each for servo, force/IO and learner); check against the real
// wiring, only these two files change.
#pragma once

#include <cstdint>

#include "board/cage/cage_table.hpp"
#include "board/ironics_iv3201a/board_table.hpp"
#include "board/mvme340/board_table.hpp"
#include "hal/board_id.hpp"

namespace mitpar::engine::cage {

// The wiring both the host's cage and the boards' platforms read (board/cage).
using board::cage::axis_wiring;
using board::cage::kForceIoDigitalConfig;
using board::cage::kForceIoTickConfig;
using board::cage::kForceIoTickPit;
using board::cage::kForceIoTickVector;
using board::cage::kJr3PortPit;
using board::cage::kMemoryBoardA24Base;
using board::cage::kMemoryBoardSize;
using board::cage::kServoTickPit;

// Each CPU's MC68681 console DUART: 16 registers on the odd byte lane.
inline constexpr std::uint32_t kDuartWindowSize = 0x20;

// Interrupt sources, and the board and level each is jumpered to.
enum class IrqSource : std::uint8_t { kServoTick, kForceIoTick, kJr3Port, kMailbox };
struct IrqRoute {
    hal::BoardId board;
    unsigned level;
    IrqSource source;
};
// Per board, highest level first: the order a 68020 takes simultaneous requests.
inline constexpr IrqRoute kIrqRoutes[] = {
    {hal::BoardId::kServo, board::iv3201a::irq_level::kServoTick, IrqSource::kServoTick},
    {hal::BoardId::kServo, board::iv3201a::irq_level::kMailbox, IrqSource::kMailbox},
    {hal::BoardId::kForceIo, board::iv3201a::irq_level::kServoTick, IrqSource::kForceIoTick},
    {hal::BoardId::kForceIo, board::iv3201a::irq_level::kMailbox, IrqSource::kMailbox},
    {hal::BoardId::kForceIo, board::iv3201a::irq_level::kJr3Port, IrqSource::kJr3Port},
    {hal::BoardId::kLearner, board::iv3201a::irq_level::kMailbox, IrqSource::kMailbox},
};

// The JR3 interface hands the port each scan as fast as the port takes it: its first
// word at the plant step, each next one as soon as the read of the last frees the latch
// (a PI/T word interval of 0), so the port ISR takes a whole scan in one interrupt.
inline constexpr std::uint64_t kJr3WordIntervalClocks = 0;

// Model time bases: the PI/T counts its CLK; the DT1401 model counts microseconds.
inline constexpr std::uint64_t kNanosecondsPerPitClock =
    1'000'000'000 / board::mvme340::kPitClockHz;
static_assert(kNanosecondsPerPitClock * board::mvme340::kPitClockHz == 1'000'000'000,
              "the PI/T clock must be a whole number of nanoseconds");
inline constexpr std::uint64_t kNanosecondsPerDt1401Tick = 1'000;

}  // namespace mitpar::engine::cage

// How the MITPAR cage is populated: which processor board owns which I/O board, where
// each axis is wired, where interrupts go, and the one board with no table of its own
// (the 2 MB memory board). Addresses come from the board tables; what is here is what
// those tables do not say. Assumptions from the thesis' description of the cage (three
// IV-3201A, one each for servo, force/IO and learner); check against the real wiring,
// only this file changes.
#pragma once

#include <cstdint>

#include "board/dt1401/board_table.hpp"
#include "board/ironics_iv3201a/board_table.hpp"
#include "board/mvme340/board_table.hpp"
#include "board/whedco_encoder/board_table.hpp"
#include "hal/board_id.hpp"
#include "hal/platform.hpp"

namespace mitpar::engine::cage {

// The 2 MB dual-ported memory board: no manual or part number known. A plain A24 D32
// memory slave answering AM 0x39/0x3D, jumpered below the IV-3201A DPRAM windows.
inline constexpr std::uint32_t kMemoryBoardA24Base = 0x200000;
inline constexpr std::uint32_t kMemoryBoardSize = 0x200000;
static_assert(kMemoryBoardA24Base + kMemoryBoardSize <= board::iv3201a::dpram::kA24Base[0]);

// Each CPU's MC68681 console DUART: 16 registers on the odd byte lane.
inline constexpr std::uint32_t kDuartWindowSize = 0x20;

// MVME340 PI/Ts: 0 = servo tick timer, 1 = JR3 port (force/IO), 2 = force/IO tick timer.
inline constexpr unsigned kServoTickPit = board::mvme340::kTickPit;
inline constexpr unsigned kJr3PortPit = board::mvme340::kJr3Pit;
inline constexpr unsigned kForceIoTickPit = 2;
inline constexpr std::uint8_t kForceIoTickVector = 0x50;  // user vector 80
static_assert(kServoTickPit != kJr3PortPit && kForceIoTickPit != kJr3PortPit &&
              kForceIoTickPit != kServoTickPit && kForceIoTickPit < board::mvme340::kPits);

inline constexpr board::mvme340::TickConfig kForceIoTickConfig{
    board::mvme340::pit_base(kForceIoTickPit), board::mvme340::kPitClockHz, kForceIoTickVector,
    true};

// Servo axes X Y Z Spin Pan Tilt: axis n on Whedco card n / 2 channel n % 2, DT1406
// channel n, DT1401 amplifier-enable line n (board/dt1401/board_table.hpp).
constexpr hal::AxisWiring axis_wiring(unsigned axis) {
    return {axis / board::whedco::kChannelsPerCard, axis % board::whedco::kChannelsPerCard, axis,
            static_cast<std::uint16_t>(1U << axis)};
}
static_assert(hal::kServoEncoderBanks == board::whedco::kCards);
static_assert(((1U << hal::kServoAxes) - 1) == board::dt1401::kAmplifierEnableLines);

// The DT1401 digital lines are one latch: the servo board drives it (amplifier enables);
// the force/IO board reads the inputs through a driver with no output lines and never
// initialises it (an init would clear the servo's enables).
inline constexpr board::dt1401::Config kForceIoDigitalConfig{
    board::dt1401::kConfig.base, board::dt1401::kConfig.conversion_poll_limit, 0};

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

// Model time bases: the PI/T counts its CLK; the DT1401 model counts microseconds.
inline constexpr std::uint64_t kNanosecondsPerPitClock =
    1'000'000'000 / board::mvme340::kPitClockHz;
static_assert(kNanosecondsPerPitClock * board::mvme340::kPitClockHz == 1'000'000'000,
              "the PI/T clock must be a whole number of nanoseconds");
inline constexpr std::uint64_t kNanosecondsPerDt1401Tick = 1'000;

}  // namespace mitpar::engine::cage

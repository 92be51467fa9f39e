// How the MITPAR cage is wired, as every processor board sees it: which timer serves
// whom, where each servo axis is wired, which digital lines whose, and the one board
// with no table of its own (the 2 MB memory board). Addresses come from the board
// tables; what is here is what those tables do not say. Assumptions from the thesis'
// description of the cage (three IV-3201A, one each for servo, force/IO and learner);
// check against the real wiring, only this file changes. The host's cage
// (host_sim/engine/cage_table.hpp) and the boards' platforms (this folder) both read it.
#pragma once

#include <cstdint>

#include "board/dt1401/board_table.hpp"
#include "board/ironics_iv3201a/board_table.hpp"
#include "board/mvme340/board_table.hpp"
#include "board/whedco_encoder/board_table.hpp"
#include "hal/platform.hpp"

namespace mitpar::board::cage {

// The 2 MB dual-ported memory board: no manual or part number known. A plain A24 D32
// memory slave answering AM 0x39/0x3D, jumpered below the IV-3201A DPRAM windows.
inline constexpr std::uint32_t kMemoryBoardA24Base = 0x200000;
inline constexpr std::uint32_t kMemoryBoardSize = 0x200000;
static_assert(kMemoryBoardA24Base + kMemoryBoardSize <= iv3201a::dpram::kA24Base[0]);

// MVME340 PI/Ts: 0 = servo tick timer, 1 = JR3 port (force/IO), 2 = force/IO tick timer.
inline constexpr unsigned kServoTickPit = mvme340::kTickPit;
inline constexpr unsigned kJr3PortPit = mvme340::kJr3Pit;
inline constexpr unsigned kForceIoTickPit = 2;
inline constexpr std::uint8_t kForceIoTickVector = 0x50;  // user vector 80
static_assert(kServoTickPit != kJr3PortPit && kForceIoTickPit != kJr3PortPit &&
              kForceIoTickPit != kServoTickPit && kForceIoTickPit < mvme340::kPits);

inline constexpr mvme340::TickConfig kForceIoTickConfig{
    mvme340::pit_base(kForceIoTickPit), mvme340::kPitClockHz, kForceIoTickVector, true};

// The learner board has no tick: its clock is the timer of the JR3 port's PI/T (force/IO
// uses only that PI/T's ports), free-running with its interrupt off, read over VMEbus.
inline constexpr unsigned kLearnerClockPit = kJr3PortPit;

// Servo axes X Y Z Spin Pan Tilt: axis n on Whedco card n / 2 channel n % 2, DT1406
// channel n, DT1401 amplifier-enable line n (board/dt1401/board_table.hpp).
constexpr hal::AxisWiring axis_wiring(unsigned axis) {
    return {axis / whedco::kChannelsPerCard, axis % whedco::kChannelsPerCard, axis,
            static_cast<std::uint16_t>(1U << axis)};
}
static_assert(hal::kServoEncoderBanks == whedco::kCards);
static_assert(((1U << hal::kServoAxes) - 1) == dt1401::kAmplifierEnableLines);

// The DT1401 digital lines are one latch: the servo board drives it (amplifier enables);
// the force/IO board reads the inputs through a driver with no output lines and never
// initialises it (an init would clear the servo's enables).
inline constexpr dt1401::Config kForceIoDigitalConfig{dt1401::kConfig.base,
                                                      dt1401::kConfig.conversion_poll_limit, 0};

}  // namespace mitpar::board::cage

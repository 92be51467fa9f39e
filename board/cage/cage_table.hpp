// How the MITPAR cage is put together: which VME address each board is jumpered to,
// how every processor board's CPU reaches them (the IV-3201A's local windows onto A16
// and A24), where interrupts go, which timer serves whom, and where each servo axis is
// wired. Each board's own table (board/<board>/board_table.hpp) describes that board
// alone; this file is the one place that combines them, and the one to change when the
// real cage is jumpered or wired differently. The boards' compositions (this folder)
// and the host's models of the cage (host_sim/engine) both read it.
//
// Assumed from the thesis' description of the cage: three IV-3201A, one each for servo,
// force/IO and learner, with the I/O boards below.
#pragma once

#include <cstdint>

#include "board/dt1401/board_table.hpp"
#include "board/dt1406/board_table.hpp"
#include "board/ironics_iv3201a/board_table.hpp"
#include "board/ironics_iv3201a/dpram_window.hpp"
#include "board/ironics_iv3201a/location_monitor_mailbox.hpp"
#include "board/ironics_iv3273/board_table.hpp"
#include "board/mvme340/board_table.hpp"
#include "board/whedco_encoder/board_table.hpp"
#include "hal/axis.hpp"
#include "hal/board_id.hpp"

namespace mitpar::board::cage {

// ---- Jumpers of the processor boards (index: hal::BoardId) ----

// A16 mailbox address of each IV-3201A, one byte each.
inline constexpr std::uint32_t kMailboxA16Address[hal::kBoardCount] = {0xFC01, 0xFC11, 0xFC21};
// A24 base of each IV-3201A's DPRAM window.
inline constexpr std::uint32_t kDpramA24Base[hal::kBoardCount] = {0x800000, 0x810000, 0x820000};

// The 2 MB dual-ported memory board: no manual or part number known. A plain A24 D32
// memory slave answering AM 0x39/0x3D, jumpered below the IV-3201A DPRAM windows.
inline constexpr std::uint32_t kMemoryBoardA24Base = 0x200000;
inline constexpr std::uint32_t kMemoryBoardSize = 0x200000;
static_assert(kMemoryBoardA24Base + kMemoryBoardSize <= kDpramA24Base[0]);

// ---- VMEbus to each CPU: every processor board is an IV-3201A, so one local map ----

constexpr std::uint32_t local_a16(std::uint32_t vme_address) {
    return iv3201a::a16_local(vme_address);
}
constexpr std::uint32_t local_a24(std::uint32_t vme_address) {
    return iv3201a::a24_local(vme_address);
}

// A board's DPRAM window on VMEbus, and as every CPU reaches it through its A24 window.
constexpr iv3201a::WindowAddress vme_dpram_window(hal::BoardId board) {
    return {kDpramA24Base[hal::index_of(board)], iv3201a::kDpramWindowSize};
}
constexpr iv3201a::WindowAddress peer_dpram_window(hal::BoardId board) {
    return {local_a24(vme_dpram_window(board).base), iv3201a::kDpramWindowSize};
}
inline constexpr iv3201a::WindowAddress kMemoryBoardWindow{local_a24(kMemoryBoardA24Base),
                                                           kMemoryBoardSize};

// Every CPU's mailbox driver: its own registers, and each board's mailbox to ring.
constexpr iv3201a::MailboxConfig mailbox_config() {
    iv3201a::MailboxConfig config{iv3201a::mailbox::kLocalBase,
                                  {},
                                  iv3201a::mailbox::kVector,
                                  static_cast<std::uint8_t>(iv3201a::irq_level::kMailbox)};
    for (unsigned board = 0; board < hal::kBoardCount; ++board) {
        config.ring_address[board] = local_a16(kMailboxA16Address[board]);
    }
    return config;
}

// ---- The I/O boards as every CPU addresses them ----

constexpr std::uint32_t pit_base(unsigned pit) {
    return local_a16(mvme340::kA16Address[pit]);
}
constexpr whedco::Config encoder_card_config(unsigned card) {
    return {local_a16(whedco::kA16Address[card]), whedco::kQrX4};
}
inline constexpr dt1406::Config kDt1406Config{local_a16(dt1406::kA16Address)};
inline constexpr iv3273::Config kSystemControllerConfig{local_a16(iv3273::kA16Address)};

// The DT1401's digital lines are one latch: lines 0-7 drive (the amplifier enables, the
// servo board's), 8-15 read (limit switches). The force/IO board reads the inputs through
// a driver with no output lines and never initialises it (an init would clear the
// servo's enables).
inline constexpr std::uint16_t kDt1401OutputLines = 0x00FF;
inline constexpr dt1401::Config kDt1401Config{local_a16(dt1401::kA16Address),
                                              dt1401::kConversionPollLimit, kDt1401OutputLines};
inline constexpr dt1401::Config kForceIoDigitalConfig{kDt1401Config.base,
                                                      dt1401::kConversionPollLimit, 0};

// MVME340 PI/Ts: 0 = servo tick timer, 1 = JR3 port (force/IO), 2 = force/IO tick timer.
inline constexpr unsigned kServoTickPit = 0;
inline constexpr unsigned kJr3PortPit = 1;
inline constexpr unsigned kForceIoTickPit = 2;
static_assert(kServoTickPit != kJr3PortPit && kForceIoTickPit != kJr3PortPit &&
              kForceIoTickPit != kServoTickPit && kForceIoTickPit < mvme340::kPits);

inline constexpr std::uint8_t kForceIoTickVector = 0x50;  // user vector 80
inline constexpr mvme340::TickConfig kServoTickConfig{pit_base(kServoTickPit), mvme340::kPitClockHz,
                                                      mvme340::kTickVector, mvme340::kTickVectored};
inline constexpr mvme340::TickConfig kForceIoTickConfig{
    pit_base(kForceIoTickPit), mvme340::kPitClockHz, kForceIoTickVector, true};
inline constexpr mvme340::PortConfig kJr3PortConfig{pit_base(kJr3PortPit), mvme340::kJr3PortVector};

// The learner board has no tick: its clock is the timer of the JR3 port's PI/T (force/IO
// uses only that PI/T's ports), free-running with its interrupt off, read over VMEbus.
inline constexpr unsigned kLearnerClockPit = kJr3PortPit;

// ---- Interrupts: which board takes each source, at which level ----

enum class IrqSource : std::uint8_t { kServoTick, kForceIoTick, kJr3Port, kMailbox };
struct IrqRoute {
    hal::BoardId board;
    unsigned level;
    IrqSource source;
};
// Per board, highest level first: the order a 68020 takes simultaneous requests.
inline constexpr IrqRoute kIrqRoutes[] = {
    {hal::BoardId::kServo, mvme340::kTimerIrqLevel, IrqSource::kServoTick},
    {hal::BoardId::kServo, iv3201a::irq_level::kMailbox, IrqSource::kMailbox},
    {hal::BoardId::kForceIo, mvme340::kTimerIrqLevel, IrqSource::kForceIoTick},
    {hal::BoardId::kForceIo, iv3201a::irq_level::kMailbox, IrqSource::kMailbox},
    {hal::BoardId::kForceIo, mvme340::kPortIrqLevel, IrqSource::kJr3Port},
    {hal::BoardId::kLearner, iv3201a::irq_level::kMailbox, IrqSource::kMailbox},
};

// ---- The servo axes (hal/axis.hpp) ----

// Where one axis is wired: its Whedco card and channel, its DT1406 channel and its
// DT1401 amplifier-enable line.
struct AxisWiring {
    unsigned encoder_card;
    unsigned encoder_channel;
    unsigned dac_channel;
    unsigned amplifier_enable_line;
};

// Indexed by hal::Axis. A new axis needs its row here; the checks below refuse a build
// where any axis is unwired or shares a channel or line with another.
inline constexpr AxisWiring kAxisWiring[] = {
    {0, 0, 0, 0},  // X
    {0, 1, 1, 1},  // Y
    {1, 0, 2, 2},  // Z
    {1, 1, 3, 3},  // Spin
    {2, 0, 4, 4},  // Pan
    {2, 1, 5, 5},  // Tilt
};

constexpr bool same_encoder(const AxisWiring& a, const AxisWiring& b) {
    return a.encoder_card == b.encoder_card && a.encoder_channel == b.encoder_channel;
}
constexpr bool wiring_is_unshared() {
    for (unsigned i = 0; i < hal::kAxisCount; ++i) {
        for (unsigned j = i + 1; j < hal::kAxisCount; ++j) {
            const AxisWiring& a = kAxisWiring[i];
            const AxisWiring& b = kAxisWiring[j];
            if (same_encoder(a, b) || a.dac_channel == b.dac_channel ||
                a.amplifier_enable_line == b.amplifier_enable_line) {
                return false;
            }
        }
    }
    return true;
}
constexpr bool wiring_fits_the_boards() {
    for (const AxisWiring& w : kAxisWiring) {
        if (w.encoder_card >= whedco::kCards || w.encoder_channel >= whedco::kChannelsPerCard ||
            w.dac_channel >= dt1406::kChannels ||
            ((1U << w.amplifier_enable_line) & kDt1401OutputLines) == 0) {
            return false;
        }
    }
    return true;
}
static_assert(sizeof(kAxisWiring) / sizeof(kAxisWiring[0]) == hal::kAxisCount,
              "every axis of hal/axis.hpp needs its row in kAxisWiring");
static_assert(wiring_is_unshared(), "two axes share an encoder, a DAC channel or an enable line");
static_assert(wiring_fits_the_boards(),
              "an axis is wired to a card, channel or line the boards do not have");

constexpr AxisWiring axis_wiring(hal::Axis axis) {
    return kAxisWiring[hal::index_of(axis)];
}
constexpr std::uint16_t amplifier_enable_mask(const AxisWiring& wiring) {
    return static_cast<std::uint16_t>(1U << wiring.amplifier_enable_line);
}
// Every axis's amplifier-enable line: the amplifiers are all on when these are driven.
constexpr std::uint16_t all_amplifier_enables() {
    std::uint16_t lines = 0;
    for (const AxisWiring& wiring : kAxisWiring) {
        lines = static_cast<std::uint16_t>(lines | amplifier_enable_mask(wiring));
    }
    return lines;
}

}  // namespace mitpar::board::cage

// Board facts for the Whedco dual-channel encoder cards (32-bit quadrature counters).
//
// No Whedco manual or register description was found in public sources. Each channel
// is modelled on an LS7166 (byte-wide data register behind an auto-incrementing
// pointer, a control register whose top two bits select MCR/ICR/OCCR/QR, a latch that
// copies the counter to the output latch so a multi-byte read is one consistent value),
// widened to 32 bits as the LS7366R is. Registers on odd bytes in A16 short I/O. Check
// against the real manual; only this file changes.
#pragma once

#include <cstdint>

#include "board/common/byte_lane.hpp"
#include "board/common/vme.hpp"

namespace mitpar::board::whedco {

inline constexpr unsigned kCards = 3;  // six servo axes, two per card
inline constexpr unsigned kChannelsPerCard = 2;
inline constexpr std::uint32_t kA16Address[kCards] = {0x9000, 0x9020, 0x9040};  // jumpered
inline constexpr std::uint8_t kAddressModifier = vme::kAmA16Supervisor;
inline constexpr std::uint32_t kWindowSize = 0x10;
inline constexpr ByteLane kLane{2, 1};

// Register numbers: channel n's data is register 2n, its control register 2n + 1.
namespace reg {
inline constexpr unsigned kData = 0;
inline constexpr unsigned kControl = 1;
inline constexpr unsigned kPerChannel = 2;
}  // namespace reg
inline constexpr unsigned kCounterBytes = 4;  // least significant byte first

inline constexpr std::uint8_t kSelectMask = 0xC0;
inline constexpr std::uint8_t kSelectMcr = 0x00;
inline constexpr std::uint8_t kSelectIcr = 0x40;
inline constexpr std::uint8_t kSelectOccr = 0x80;
inline constexpr std::uint8_t kSelectQr = 0xC0;
// Master control register.
inline constexpr std::uint8_t kMcrResetPointer = 0x01;
inline constexpr std::uint8_t kMcrLatchCounter = 0x02;  // counter -> output latch
inline constexpr std::uint8_t kMcrResetCounter = 0x04;
inline constexpr std::uint8_t kMcrLoadPreset = 0x08;  // preset register -> counter
inline constexpr std::uint8_t kMcrMasterReset = 0x20;
// Input control register.
inline constexpr std::uint8_t kIcrEnableInputs = 0x08;
// Quadrature register (bits 1-0).
inline constexpr std::uint8_t kQrModeMask = 0x03;
inline constexpr std::uint8_t kQrCountingOff = 0x00;
inline constexpr std::uint8_t kQrX1 = 0x01;
inline constexpr std::uint8_t kQrX2 = 0x02;
inline constexpr std::uint8_t kQrX4 = 0x03;

struct Config {
    std::uint32_t base;  // as the CPU addresses the card
    std::uint8_t quadrature_mode;
};

}  // namespace mitpar::board::whedco

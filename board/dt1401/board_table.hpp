// Board facts for the Data Translation DT1401 (12-bit ADC with gains, 2 DACs, 16 DIO).
//
// No DT1401 manual was found in public sources. The register map is modelled on the
// same vendor's documented DT2811 (Linux comedi dt2811.c): a control/status register
// with DONE/ERROR/BUSY, a channel/gain register whose write starts a conversion in
// mode 0, 12-bit offset-binary data. As a VME A16/D16 slave the registers are 16-bit
// words at even offsets. Everything here must be checked against the real manual;
// only this file changes.
#pragma once

#include <cstdint>

#include "board/common/converter_coding.hpp"
#include "board/common/vme.hpp"

namespace mitpar::board::dt1401 {

inline constexpr std::uint32_t kA16Address = 0x8000;  // jumpered on A15-A5
inline constexpr std::uint8_t kAddressModifier = vme::kAmA16Supervisor;
inline constexpr std::uint32_t kWindowSize = 0x20;

namespace reg {                                           // byte offsets of the 16-bit registers
inline constexpr std::uint32_t kAdcStatus = 0x00;         // r: status; w: control
inline constexpr std::uint32_t kAdcChannelGain = 0x02;    // w: starts a conversion
inline constexpr std::uint32_t kAdcData = 0x04;           // r: 12-bit result, clears DONE
inline constexpr std::uint32_t kDac0 = 0x06;              // DAC n at kDac0 + 2n
inline constexpr std::uint32_t kDigitalOut = 0x0A;        // output latch (r/w)
inline constexpr std::uint32_t kDigitalIn = 0x0C;         // r: line levels
inline constexpr std::uint32_t kDigitalDirection = 0x0E;  // 1 = output
}  // namespace reg

inline constexpr std::uint16_t kStatusDone = 0x0080;
inline constexpr std::uint16_t kStatusError = 0x0040;  // overrun or converter fault
inline constexpr std::uint16_t kStatusBusy = 0x0020;
inline constexpr std::uint16_t kControlClearError = 0x0010;
inline constexpr std::uint16_t kControlInterruptEnable = 0x0004;
inline constexpr std::uint16_t kControlModeMask = 0x0003;  // 0: software start
inline constexpr std::uint16_t kChannelMask = 0x000F;
inline constexpr unsigned kGainShift = 6;
inline constexpr std::uint16_t kGainCodeMask = 0x0003;
inline constexpr unsigned kGains[] = {1, 2, 4, 8};  // index = gain code

inline constexpr unsigned kAdcChannels = 16;
inline constexpr unsigned kDacChannels = 2;
inline constexpr unsigned kDigitalLines = 16;
inline constexpr ConverterCoding kCoding = ConverterCoding::kOffsetBinary;
inline constexpr float kMinVolts = -10.0F;
inline constexpr float kMaxVolts = 10.0F;
inline constexpr unsigned kBits = 12;

// Status reads before a conversion counts as lost: a DT2811-class conversion is ~25 us
// and one D16 status read over VME ~1 us, so this is a wide margin.
inline constexpr std::uint32_t kConversionPollLimit = 100;

struct Config {
    std::uint32_t base;  // as the CPU addresses the board
    std::uint32_t conversion_poll_limit;
    std::uint16_t output_lines;  // the digital lines this driver drives (direction 1)
};

}  // namespace mitpar::board::dt1401

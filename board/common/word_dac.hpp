// DACs with one 16-bit data register per channel (the DT boards): range-check the
// counts, code them, one word write.
#pragma once

#include <cstdint>

#include "board/common/bus.hpp"
#include "board/common/converter_coding.hpp"
#include "hal/status.hpp"

namespace mitpar::board {

struct WordDacLayout {
    std::uint32_t first_register;  // channel n at first_register + 2n
    unsigned channels;
    ConverterCoding coding;
};

template <Bus B>
hal::Status write_word_dac(B& bus, std::uint32_t base, const WordDacLayout& layout,
                           unsigned channel, std::int16_t counts) {
    if (channel >= layout.channels || !fits_signed12(counts)) {
        return hal::Status::kInvalidArgument;
    }
    bus.write16(base + layout.first_register + 2 * channel, from_signed12(counts, layout.coding));
    return bus_status(bus);
}

}  // namespace mitpar::board

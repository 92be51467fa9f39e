// 8-bit peripherals on a 16-bit bus sit on one byte lane: register n appears at
// base + n * stride + lane (MC68230, MC68681: stride 2, lane 1 = D7-D0 at odd bytes).
#pragma once

#include <cstdint>

namespace mitpar::board {

struct ByteLane {
    std::uint32_t stride;
    std::uint32_t lane;

    constexpr std::uint32_t offset_of(unsigned reg) const { return reg * stride + lane; }
    // The register an offset decodes to; false if the offset is not on the lane.
    constexpr bool decode(std::uint32_t offset, unsigned& reg) const {
        if (offset < lane || (offset - lane) % stride != 0) {
            return false;
        }
        reg = static_cast<unsigned>((offset - lane) / stride);
        return true;
    }

    friend constexpr bool operator==(const ByteLane&, const ByteLane&) = default;
};

}  // namespace mitpar::board

// A window of shared memory: this board's dual-ported RAM, a peer's DPRAM seen over
// VMEbus, or the memory board. Only aligned 32-bit word accesses, no read-modify-write
// across the bus (a TAS is not guaranteed to be atomic across VMEbus masters on every
// backplane).
#pragma once

#include <cstddef>
#include <cstdint>

namespace mitpar::hal {

struct SharedWindow {
    volatile std::uint32_t* words = nullptr;
    std::size_t word_count = 0;

    std::uint32_t load(std::size_t index) const { return words[index]; }
    void store(std::size_t index, std::uint32_t value) const { words[index] = value; }
    bool contains(std::size_t index, std::size_t count) const {
        return index <= word_count && count <= word_count - index;
    }
    SharedWindow slice(std::size_t index, std::size_t count) const {
        return contains(index, count) ? SharedWindow{words + index, count} : SharedWindow{};
    }
};

}  // namespace mitpar::hal

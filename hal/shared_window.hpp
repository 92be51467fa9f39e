// A window of shared memory: this board's dual-ported RAM, a peer's DPRAM seen over
// VMEbus, or the memory board. Only aligned 32-bit word accesses, no read-modify-write
// across the bus (a TAS is not guaranteed to be atomic across VMEbus masters on every
// backplane).
//
// The words are in the byte order of the CPU that reads them, except where a
// little-endian host looks at memory the 68020s share (the emulated cage's buffers hold
// their bytes big-endian, as VMEbus does): such a window is byte_swapped, and a load or
// store swaps as a little-endian VME master's interface would. On a big-endian CPU no
// window is swapped and the test compiles away.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>

namespace mitpar::hal {

struct SharedWindow {
    volatile std::uint32_t* words = nullptr;
    std::size_t word_count = 0;
    bool byte_swapped = false;

    std::uint32_t load(std::size_t index) const { return in_cpu_order(words[index]); }
    void store(std::size_t index, std::uint32_t value) const { words[index] = in_cpu_order(value); }
    bool contains(std::size_t index, std::size_t count) const {
        return index <= word_count && count <= word_count - index;
    }
    SharedWindow slice(std::size_t index, std::size_t count) const {
        return contains(index, count) ? SharedWindow{words + index, count, byte_swapped}
                                      : SharedWindow{};
    }

  private:
    std::uint32_t in_cpu_order(std::uint32_t word) const {
        if constexpr (std::endian::native == std::endian::little) {
            if (byte_swapped) {
                return __builtin_bswap32(word);
            }
        }
        return word;
    }
};

}  // namespace mitpar::hal

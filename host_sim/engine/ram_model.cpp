#include "host_sim/engine/ram_model.hpp"

namespace mitpar::engine {

namespace {
// Byte b of a word (0 = most significant, the lowest address on a big-endian bus).
unsigned shift_of(std::uint32_t offset, unsigned bytes) {
    return 8 * (4 - bytes - (offset & 3));
}
std::uint32_t mask_of(unsigned bytes) {
    return bytes == 4 ? 0xFFFFFFFF : (1U << (8 * bytes)) - 1;
}
}  // namespace

// Misaligned word and long accesses are address errors on the 68020 for longs across
// words; the drivers never make them, so they simply read within the containing word.
std::uint32_t RamModel::read(std::uint32_t offset, devices::AccessSize size) {
    const auto bytes = static_cast<unsigned>(size);
    const std::uint32_t word = words_[offset / 4];
    return (word >> shift_of(offset & ~(bytes - 1), bytes)) & mask_of(bytes);
}

void RamModel::write(std::uint32_t offset, devices::AccessSize size, std::uint32_t value) {
    const auto bytes = static_cast<unsigned>(size);
    const unsigned shift = shift_of(offset & ~(bytes - 1), bytes);
    const std::uint32_t mask = mask_of(bytes) << shift;
    std::uint32_t& word = words_[offset / 4];
    word = (word & ~mask) | ((value << shift) & mask);
}

}  // namespace mitpar::engine

#include "host_sim/emulated/cage_memory.hpp"

#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>

#include "board/cage/cage_table.hpp"
#include "board/ironics_iv3201a/board_table.hpp"

namespace mitpar::emulated {

namespace {
constexpr std::size_t kPage = 0x1000;
}

HostPages::HostPages(std::uint32_t bytes) : size_(bytes) {
    if (bytes == 0 || bytes % kPage != 0) {
        throw std::invalid_argument("host pages: " + std::to_string(bytes) +
                                    " bytes is not a whole number of 4 KB pages");
    }
    void* p = std::aligned_alloc(kPage, bytes);
    if (p == nullptr) {
        throw std::bad_alloc();
    }
    std::memset(p, 0, bytes);
    data_.reset(static_cast<std::uint8_t*>(p));
}

void HostPages::Free::operator()(std::uint8_t* p) const {
    std::free(p);
}

CageMemory::CageMemory()
    : dpram_{HostPages(board::iv3201a::kDpramWindowSize),
             HostPages(board::iv3201a::kDpramWindowSize),
             HostPages(board::iv3201a::kDpramWindowSize)},
      memory_board_(board::cage::kMemoryBoardSize) {}

hal::SharedWindow host_view(HostPages& pages) {
    // Page-aligned: the words are aligned for the host too.
    return {reinterpret_cast<volatile std::uint32_t*>(pages.bytes().data()),
            pages.size() / sizeof(std::uint32_t), true};
}

std::uint32_t load_be32(std::span<const std::uint8_t> bytes, std::uint32_t offset) {
    if (std::size_t{offset} + 4 > bytes.size()) {
        throw std::out_of_range("long word at offset " + std::to_string(offset) +
                                " is past the buffer's " + std::to_string(bytes.size()) + " bytes");
    }
    return std::uint32_t{bytes[offset]} << 24 | std::uint32_t{bytes[offset + 1]} << 16 |
           std::uint32_t{bytes[offset + 2]} << 8 | bytes[offset + 3];
}

void store_be32(std::span<std::uint8_t> bytes, std::uint32_t offset, std::uint32_t value) {
    if (std::size_t{offset} + 4 > bytes.size()) {
        throw std::out_of_range("long word at offset " + std::to_string(offset) +
                                " is past the buffer's " + std::to_string(bytes.size()) + " bytes");
    }
    for (unsigned i = 0; i < 4; ++i) {
        bytes[offset + i] = static_cast<std::uint8_t>(value >> (24 - 8 * i));
    }
}

}  // namespace mitpar::emulated

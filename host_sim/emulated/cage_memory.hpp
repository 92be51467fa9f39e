// The memory the emulated CPUs share: each processor board's DPRAM window and the 2 MB
// memory board, one host buffer each, which every CPU maps directly (emulated_cpu.hpp).
// The bytes are big-endian, as the 68020 stores them; a host reader decodes them so.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "hal/board_id.hpp"
#include "hal/shared_window.hpp"

namespace mitpar::emulated {

// Page-aligned host memory Unicorn can map (uc_mem_map_ptr), zeroed.
class HostPages {
  public:
    explicit HostPages(std::uint32_t bytes);
    std::span<std::uint8_t> bytes() { return {data_.get(), size_}; }
    std::span<const std::uint8_t> bytes() const { return {data_.get(), size_}; }
    std::uint32_t size() const { return size_; }

  private:
    struct Free {
        void operator()(std::uint8_t* p) const;
    };
    std::unique_ptr<std::uint8_t, Free> data_;
    std::uint32_t size_;
};

class CageMemory {
  public:
    CageMemory();

    HostPages& dpram(hal::BoardId board) { return dpram_[hal::index_of(board)]; }
    const HostPages& dpram(hal::BoardId board) const { return dpram_[hal::index_of(board)]; }
    HostPages& memory_board() { return memory_board_; }

  private:
    std::array<HostPages, hal::kBoardCount> dpram_;
    HostPages memory_board_;
};

// The buffer as a little-endian host reads it over VMEbus: its words byte-swapped
// (hal/shared_window.hpp), as the host's log reader takes the memory board.
hal::SharedWindow host_view(HostPages& pages);

// Big-endian words of a buffer; throw std::out_of_range past its end.
std::uint32_t load_be32(std::span<const std::uint8_t> bytes, std::uint32_t offset);
void store_be32(std::span<std::uint8_t> bytes, std::uint32_t offset, std::uint32_t value);

}  // namespace mitpar::emulated

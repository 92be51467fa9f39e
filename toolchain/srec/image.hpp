#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <vector>

namespace mitpar::srec {

// A program image as memory contents: non-overlapping, coalesced runs of bytes, plus the
// S0 header and the entry address. Built by the reader, consumed by the writer, the
// loader and the emulator (which only needs for_each_chunk and entry).
class Image {
  public:
    using ChunkVisitor = std::function<void(std::uint32_t address, std::span<const std::uint8_t>)>;

    // Places bytes at address. Throws std::invalid_argument if any byte is already set
    // or the run passes the top of the 32-bit address space.
    void add(std::uint32_t address, std::span<const std::uint8_t> bytes);
    // First set address in [address, address + size), if any.
    std::optional<std::uint32_t> first_overlap(std::uint32_t address, std::uint64_t size) const;

    // Visits each contiguous run in ascending address order.
    void for_each_chunk(const ChunkVisitor& visit) const;
    std::size_t chunk_count() const { return chunks_.size(); }
    std::size_t size_bytes() const;
    bool empty() const { return chunks_.empty(); }
    // Lowest set address and one past the highest (as 64 bits: the end may be 2^32).
    std::uint32_t lowest_address() const;
    std::uint64_t end_address() const;

    std::optional<std::uint32_t> entry() const { return entry_; }
    void set_entry(std::uint32_t address) { entry_ = address; }
    const std::vector<std::uint8_t>& header() const { return header_; }
    void set_header(std::vector<std::uint8_t> header) { header_ = std::move(header); }

    bool operator==(const Image&) const = default;

  private:
    std::map<std::uint32_t, std::vector<std::uint8_t>> chunks_;  // start -> bytes
    std::optional<std::uint32_t> entry_;
    std::vector<std::uint8_t> header_;
};

}  // namespace mitpar::srec

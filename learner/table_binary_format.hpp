#pragma once

#include <cstddef>
#include <cstdint>

#include "learner/state_table.hpp"

namespace mitpar::learner {

// Compact binary form of the table, big-endian (the boards' byte order):
//   "MLST"  u16 version  u16 saved moves (10)  u32 entry count
//   per entry: u8 index count, 7 x i16 index (unused 0), 10 x i16 distance, u32 visits
//   u32 CRC-32 of everything before it
inline constexpr std::uint16_t kTableBinaryVersion = 1;
inline constexpr std::size_t kTableBinaryHeader = 12;
inline constexpr std::size_t kTableBinaryEntry = 1 + 2 * kMaxStateDimension + 2 * kSavedMoves + 4;

enum class BinaryStatus : std::uint8_t {
    kOk,
    kBufferTooSmall,  // write: nothing was written
    kTruncated,       // read: shorter than its header says
    kBadMagic,
    kBadVersion,
    kBadCrc,
    kBadEntry,   // an index count out of range, or zero visits
    kDuplicate,  // a state twice, or already in the table
    kTableFull,
};

const char* binary_status_name(BinaryStatus status);

std::size_t table_binary_size(const StateTable& table);

BinaryStatus write_table_binary(const StateTable& table, std::uint8_t* out, std::size_t size,
                                std::size_t* written);

// write_table_binary's bytes in pieces, for a writer that must not hold the CPU long:
// begin(), then write_entries() until it returns false (the CRC follows the last entry).
// The table must stay unchanged until then.
class TableBinaryWriter {
  public:
    // kBufferTooSmall if the table's binary form does not fit `size`: nothing was written.
    BinaryStatus begin(const StateTable& table, std::uint8_t* out, std::size_t size);
    // Up to `entries` more entries; true while some (or the CRC) remain.
    bool write_entries(std::size_t entries);
    // Bytes written so far; table_binary_size(table) once done.
    std::size_t written() const { return static_cast<std::size_t>(p_ - out_); }

  private:
    const StateTable* table_ = nullptr;
    std::uint8_t* out_ = nullptr;
    std::uint8_t* p_ = nullptr;
    std::size_t next_ = 0;
    std::uint32_t crc_ = 0;
    bool done_ = true;
};

// Appends the stored entries to `table`; on any error the table is left as it was.
BinaryStatus read_table_binary(const std::uint8_t* data, std::size_t size, StateTable& table);

}  // namespace mitpar::learner

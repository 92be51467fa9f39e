// The learned table on the memory board as two copies, A and B, so that a save cut short
// at any point (power, reset, a bus error) never loses the last good table.
//
// Each copy is half the window:
//   word 0  magic "MLTC" (0 while the copy is being written)
//   word 1  generation (1 for the first save, +1 per save)
//   word 2  body length in bytes
//   word 3  CRC-32 of the body bytes
//   word 4  CRC-32 of words 0..3 (big-endian bytes)
//   word 5… body: learner::write_table_binary's bytes, four to a word, first in bits 31..24
//
// save() writes the copy that does not hold the newest good table: magic cleared first,
// then the body, then words 1..4, the magic last. Until that last store the copy is
// invalid, so load() still takes the other one. load() takes the valid copy with the
// highest generation and falls back to the other if its body fails a check.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/learner/word_store.hpp"
#include "hal/status.hpp"
#include "learner/state_table.hpp"
#include "learner/table_binary_format.hpp"

namespace mitpar::firmware::learner {

inline constexpr std::uint32_t kTableCopyMagic = 0x4D4C5443u;  // "MLTC"
inline constexpr std::size_t kTableCopyHeaderWords = 5;

// Bytes of write_table_binary's output for a table of `capacity` states.
constexpr std::size_t table_binary_capacity(std::size_t capacity) {
    return mitpar::learner::kTableBinaryHeader + capacity * mitpar::learner::kTableBinaryEntry + 4;
}

// Words of memory-board window both copies need for a table of `capacity` states.
constexpr std::size_t table_store_words(std::size_t capacity) {
    return 2 * (kTableCopyHeaderWords + (table_binary_capacity(capacity) + 3) / 4);
}

class TableStore {
  public:
    // scratch holds one table's binary form (table_binary_capacity of the table).
    TableStore(WordStore& memory, std::span<std::uint8_t> scratch);

    // kOverflow if the table does not fit the scratch or a copy: nothing was written.
    hal::Status save(const mitpar::learner::StateTable& table);

    // Into an empty table (kInvalidArgument otherwise). kNotReady: no valid copy (never
    // saved, or both damaged). kOverflow: the stored table has more states than `table`
    // holds. On any error the table stays empty.
    hal::Status load(mitpar::learner::StateTable& table);

    // Of the newest valid copy, as of the last save() or load(); 0 if none.
    std::uint32_t generation() const { return generation_; }
    // 0 for copy A, 1 for B, of the newest valid copy (meaningful when generation() > 0).
    unsigned newest_copy() const { return newest_copy_; }

  private:
    struct Header {
        std::uint32_t generation = 0;
        std::uint32_t length = 0;
        std::uint32_t body_crc = 0;
        bool valid = false;
    };

    std::size_t copy_words() const { return memory_.word_count() / 2; }
    std::size_t body_capacity() const;
    Header read_header(unsigned copy) const;
    bool read_body(unsigned copy, const Header& header);
    void find_newest();

    WordStore& memory_;
    std::span<std::uint8_t> scratch_;
    std::uint32_t generation_ = 0;
    unsigned newest_copy_ = 0;
};

}  // namespace mitpar::firmware::learner

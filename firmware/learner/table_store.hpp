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
// A save writes the copy that does not hold the newest good table: magic cleared first,
// then the body, then words 1..4, the magic last. Until that last store the copy is
// invalid, so load() still takes the other one. load() takes the valid copy with the
// highest generation and falls back to the other if its body fails a check.
//
// A save runs in pieces so that no background pass holds the learner for long: begin_save()
// reads the two headers, then each save_step() loads or stores at most
// kTableSaveWordsPerStep words of the memory board: the newest copy's body checked (a copy
// damaged since it was written must not make the save overwrite the only good one), the
// table put into the scratch in binary, the body written, and last the header words and
// the magic (the binary form, kTableSaveEntriesPerStep entries a step, touches only the
// scratch). A save left unfinished (a reset) is a save cut short: the previous table loads.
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
// Memory-board words one save_step() loads or stores at most (its last piece also stores
// the 5 header words and, after a generation restart, retires the other copy). Measured
// on the emulated 68020: see docs/architecture.md ("The learner's end of an assembly").
inline constexpr std::size_t kTableSaveWordsPerStep = 48;
// Table entries one save_step() puts into binary form at most (about 10 words each, no
// memory-board access); measured the same way.
inline constexpr std::size_t kTableSaveEntriesPerStep = 8;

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

    // The whole save at once (begin_save, then save_step until it is done). kOverflow if the
    // table does not fit the scratch or a copy: nothing was written.
    hal::Status save(const mitpar::learner::StateTable& table);

    // Starts a save of `table`, which must stay unchanged until saving() is false (its binary
    // form is taken by a later step). kOverflow if it does not fit the scratch or a copy,
    // kNotReady if a save is in progress: nothing was written, nothing started.
    hal::Status begin_save(const mitpar::learner::StateTable& table);
    // One piece of the save in progress; false once it is done (or if none was). A save
    // that was started always completes with kOk unless the table grew past the scratch
    // (then kOverflow, and the store is as a save cut short leaves it).
    bool save_step();
    bool saving() const { return phase_ != Phase::kNone; }
    // How the last save that finished ended.
    hal::Status last_save() const { return last_save_; }

    // Into an empty table (kInvalidArgument otherwise). kNotReady: no valid copy (never
    // saved, or both damaged). kOverflow: the stored table has more states than `table`
    // holds. On any error the table stays empty.
    hal::Status load(mitpar::learner::StateTable& table);

    // Of the newest valid copy, as of the last save that finished or load(); 0 if none.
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

    enum class Phase : std::uint8_t { kNone, kCheck, kSerialise, kBody, kSeal };

    std::size_t copy_words() const { return memory_.word_count() / 2; }
    std::size_t body_capacity() const;
    Header read_header(unsigned copy) const;
    bool read_body(unsigned copy, const Header& header);
    void check_step();
    void serialise_step();
    void body_step();
    void seal_step();
    void finish(hal::Status status);

    WordStore& memory_;
    std::span<std::uint8_t> scratch_;
    std::uint32_t generation_ = 0;
    unsigned newest_copy_ = 0;

    // The save in progress.
    Phase phase_ = Phase::kNone;
    hal::Status last_save_ = hal::Status::kOk;
    const mitpar::learner::StateTable* saving_ = nullptr;
    Header candidates_[2] = {};  // valid headers, the higher generation first
    unsigned candidate_copy_[2] = {};
    unsigned candidate_count_ = 0;
    unsigned candidate_ = 0;               // the one whose body is being checked
    std::uint32_t newest_generation_ = 0;  // of the newest good copy found; 0: none
    unsigned newest_save_copy_ = 0;
    std::size_t offset_ = 0;  // bytes of the body checked or written
    std::uint32_t crc_ = 0;   // of those bytes
    mitpar::learner::TableBinaryWriter binary_{};
    bool binary_begun_ = false;
    std::size_t length_ = 0;  // of the body being written
    unsigned target_ = 0;
    std::uint32_t target_generation_ = 0;
    bool restart_ = false;
};

}  // namespace mitpar::firmware::learner

#include "firmware/learner/table_store.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "learner/crc32.hpp"
#include "learner/table_text_format.hpp"

namespace mitpar::firmware::learner {
namespace {

namespace lrn = mitpar::learner;
using Table = lrn::FixedStateTable<64>;

// The memory board behind a wrapper that stops after `budget` bytes have been stored: the
// word that crosses the limit gets only its first bytes (bits 31..24 first, the byte order
// of the boards), as a D8/D16 transfer cut short would leave it.
class TearingStore final : public WordStore {
  public:
    explicit TearingStore(std::vector<std::uint32_t>& memory) : memory_(memory) {}
    std::size_t word_count() const override { return memory_.size(); }
    std::uint32_t load(std::size_t index) const override {
        ++loaded_;
        return memory_.at(index);
    }
    void store(std::size_t index, std::uint32_t value) override {
        const std::size_t bytes = budget_ < 4 ? budget_ : 4;
        const std::uint32_t mask = bytes == 4 ? 0xFFFFFFFFu : ~(0xFFFFFFFFu >> (8 * bytes));
        memory_.at(index) = (memory_.at(index) & ~mask) | (value & mask);
        budget_ -= bytes;
        stored_ += 4;
    }
    void set_budget(std::size_t bytes) { budget_ = bytes; }
    std::size_t stored() const { return stored_; }
    std::size_t loaded() const { return loaded_; }  // words

  private:
    std::vector<std::uint32_t>& memory_;
    std::size_t budget_ = std::numeric_limits<std::size_t>::max();
    std::size_t stored_ = 0;
    mutable std::size_t loaded_ = 0;
};

void fill(Table& table, int rows, int salt) {
    for (int i = 0; i < rows; ++i) {
        lrn::StateKey key;
        key.count = 5;
        for (std::size_t k = 0; k < 5; ++k) {
            key.index[k] = static_cast<std::int16_t>((i + static_cast<int>(k) * 3) % 6);
        }
        key.index[4] = static_cast<std::int16_t>(i / 6);
        ASSERT_EQ(table.record_distance(key, (i * 7 + salt) % 9 - 4), lrn::TableStatus::kOk);
    }
}

std::string text_of(const lrn::StateTable& table) {
    std::string text(16 * 1024, '\0');
    text.resize(lrn::dump_table_text(table, text.data(), text.size()).bytes);
    return text;
}

struct Board {
    std::vector<std::uint32_t> memory = std::vector<std::uint32_t>(table_store_words(64), 0);
    std::vector<std::uint8_t> scratch = std::vector<std::uint8_t>(table_binary_capacity(64));
    TearingStore words{memory};
    TableStore store{words, scratch};

    std::string load_text(hal::Status* status = nullptr) {
        // A reboot: nothing known but the memory (a scratch of its own, so that a save in
        // progress in `store` can go on after the look).
        std::vector<std::uint8_t> own(scratch.size());
        TableStore fresh(words, own);
        Table table;
        const hal::Status s = fresh.load(table);
        if (status != nullptr) {
            *status = s;
        }
        return s == hal::Status::kOk ? text_of(table) : std::string("<none>");
    }
};

// For every byte at which a save can stop, the table that loads is the one before it;
// once the save is complete, it is the new one. Covers each copy as the target and the
// very first save.
TEST(TableStore, ASaveTornAtEveryBytePositionLeavesThePreviousTableLoadable) {
    std::vector<Table> versions(3);
    fill(versions[0], 20, 1);
    fill(versions[1], 23, 2);
    fill(versions[2], 30, 3);
    Table next;
    fill(next, 31, 4);
    const std::string next_text = text_of(next);

    for (std::size_t earlier = 0; earlier <= versions.size(); ++earlier) {
        Board board;
        for (std::size_t v = 0; v < earlier; ++v) {
            ASSERT_EQ(board.store.save(versions[v]), hal::Status::kOk);
        }
        const std::string previous = earlier == 0 ? "<none>" : text_of(versions[earlier - 1]);
        ASSERT_EQ(board.load_text(), previous);
        const std::vector<std::uint32_t> before = board.memory;

        const std::size_t start = board.words.stored();
        ASSERT_EQ(board.store.save(next), hal::Status::kOk);
        const std::size_t save_bytes = board.words.stored() - start;
        ASSERT_GT(save_bytes, lrn::table_binary_size(next));

        for (std::size_t k = 0; k <= save_bytes; ++k) {
            board.memory = before;
            board.words.set_budget(k);
            TableStore writer(board.words, board.scratch);
            ASSERT_EQ(writer.save(next), hal::Status::kOk);
            board.words.set_budget(std::numeric_limits<std::size_t>::max());
            hal::Status status = hal::Status::kOk;
            const std::string loaded = board.load_text(&status);
            if (k < save_bytes) {
                ASSERT_EQ(loaded, previous) << "save cut after " << k << " of " << save_bytes
                                            << " bytes, " << earlier << " earlier saves";
                ASSERT_EQ(status, earlier == 0 ? hal::Status::kNotReady : hal::Status::kOk);
            } else {
                ASSERT_EQ(loaded, next_text);
            }
        }
    }
}

TEST(TableStore, GenerationsCountSavesAndAlternateCopies) {
    Board board;
    Table a, b, c;
    fill(a, 3, 1);
    fill(b, 4, 1);
    fill(c, 5, 1);
    ASSERT_EQ(board.store.save(a), hal::Status::kOk);
    EXPECT_EQ(board.store.generation(), 1u);
    const unsigned first = board.store.newest_copy();
    ASSERT_EQ(board.store.save(b), hal::Status::kOk);
    EXPECT_EQ(board.store.generation(), 2u);
    EXPECT_NE(board.store.newest_copy(), first);
    ASSERT_EQ(board.store.save(c), hal::Status::kOk);
    EXPECT_EQ(board.store.newest_copy(), first);
    EXPECT_EQ(board.load_text(), text_of(c));

    TableStore reboot(board.words, board.scratch);
    Table loaded;
    ASSERT_EQ(reboot.load(loaded), hal::Status::kOk);
    EXPECT_EQ(reboot.generation(), 3u);
}

TEST(TableStore, ABitFlipAnywhereInTheNewestCopyFallsBackToTheOther) {
    Board board;
    Table older, newer;
    fill(older, 6, 1);
    fill(newer, 9, 2);
    ASSERT_EQ(board.store.save(older), hal::Status::kOk);
    ASSERT_EQ(board.store.save(newer), hal::Status::kOk);
    const std::size_t base = board.store.newest_copy() * (board.memory.size() / 2);
    const std::size_t length = lrn::table_binary_size(newer);
    const std::size_t used = kTableCopyHeaderWords + (length + 3) / 4;
    const std::vector<std::uint32_t> good = board.memory;
    for (std::size_t word = 0; word < used; ++word) {
        for (unsigned bit = 0; bit < 32; ++bit) {
            board.memory = good;
            board.memory[base + word] ^= 1u << bit;
            // The padding after the body's last byte carries nothing: the copy stays good.
            const std::size_t byte = 4 * (word - kTableCopyHeaderWords) + (3 - bit / 8);
            const bool padding = word >= kTableCopyHeaderWords && byte >= length;
            ASSERT_EQ(board.load_text(), text_of(padding ? newer : older))
                << "word " << word << " bit " << bit;
        }
    }
}

TEST(TableStore, ASaveAfterDamageKeepsTheOnlyGoodCopy) {
    Board board;
    Table older, newer, third;
    fill(older, 6, 1);
    fill(newer, 9, 2);
    fill(third, 12, 3);
    ASSERT_EQ(board.store.save(older), hal::Status::kOk);
    ASSERT_EQ(board.store.save(newer), hal::Status::kOk);
    const unsigned damaged = board.store.newest_copy();
    board.memory[damaged * (board.memory.size() / 2) + kTableCopyHeaderWords] ^= 0x10u;
    // The next save must go over the damaged copy; cut it short and the older one is left.
    board.words.set_budget(40);
    ASSERT_EQ(board.store.save(third), hal::Status::kOk);
    board.words.set_budget(std::numeric_limits<std::size_t>::max());
    EXPECT_EQ(board.load_text(), text_of(older));
    ASSERT_EQ(board.store.save(third), hal::Status::kOk);
    EXPECT_EQ(board.store.newest_copy(), damaged);
    EXPECT_EQ(board.load_text(), text_of(third));
}

// Writes copy `copy` whole, as a save would, with `generation` and `body` (bytes).
void seal_copy(std::vector<std::uint32_t>& memory, unsigned copy, std::uint32_t generation,
               const std::vector<std::uint8_t>& body) {
    const std::size_t base = copy * (memory.size() / 2);
    for (std::size_t i = 0; i < body.size(); ++i) {
        std::uint32_t& word = memory[base + kTableCopyHeaderWords + i / 4];
        const unsigned shift = 24 - 8 * static_cast<unsigned>(i % 4);
        word = (word & ~(0xFFu << shift)) | static_cast<std::uint32_t>(body[i]) << shift;
    }
    const auto length = static_cast<std::uint32_t>(body.size());
    const std::uint32_t body_crc = lrn::crc32(body.data(), body.size());
    const std::uint32_t header[] = {kTableCopyMagic, generation, length, body_crc};
    std::uint8_t bytes[16];
    for (std::size_t i = 0; i < 16; ++i) {
        bytes[i] = static_cast<std::uint8_t>(header[i / 4] >> (24 - 8 * (i % 4)));
    }
    memory[base] = kTableCopyMagic;
    memory[base + 1] = generation;
    memory[base + 2] = length;
    memory[base + 3] = body_crc;
    memory[base + 4] = lrn::crc32(bytes, sizeof bytes);
}

// Found by tests/fuzz/firmware/learner/table_store_fuzz.cpp: copy A held the table
// (generation 1), copy B a whole copy of 1311 zero bytes numbered 0xFFFFFFFF. The boot
// load fell back to A; the next save numbered its copy 0 (no copy) over A, and the table
// was gone.
TEST(TableStore, ASaveAfterTheLargestGenerationKeepsTheTable) {
    Board board;
    Table table;
    fill(table, 6, 1);
    ASSERT_EQ(board.store.save(table), hal::Status::kOk);
    seal_copy(board.memory, 1, 0xFFFFFFFFu, std::vector<std::uint8_t>(1311, 0));

    TableStore booted(board.words, board.scratch);
    Table loaded;
    ASSERT_EQ(booted.load(loaded), hal::Status::kOk);
    ASSERT_EQ(text_of(loaded), text_of(table));
    ASSERT_EQ(booted.save(loaded), hal::Status::kOk);
    EXPECT_EQ(booted.generation(), 1u);
    EXPECT_EQ(board.load_text(), text_of(table));
    ASSERT_EQ(booted.save(loaded), hal::Status::kOk);
    EXPECT_EQ(booted.generation(), 2u);
    EXPECT_EQ(board.load_text(), text_of(table));
}

// A save after the largest generation, cut short at any byte, leaves the table before it
// or (once whole) the new one, never none.
TEST(TableStore, ASaveThatRestartsTheGenerationsTornAnywhereLeavesATable) {
    Table older, newer;
    fill(older, 6, 1);
    fill(newer, 9, 2);
    std::vector<std::uint8_t> binary(table_binary_capacity(64));
    std::size_t length = 0;
    ASSERT_EQ(lrn::write_table_binary(older, binary.data(), binary.size(), &length),
              lrn::BinaryStatus::kOk);
    binary.resize(length);
    for (std::size_t budget = 0;; budget += 4) {
        Board board;
        seal_copy(board.memory, 1, 0xFFFFFFFFu, binary);
        TableStore booted(board.words, board.scratch);
        Table loaded;
        ASSERT_EQ(booted.load(loaded), hal::Status::kOk);
        board.words.set_budget(budget);
        ASSERT_EQ(booted.save(newer), hal::Status::kOk);
        const bool whole = board.words.stored() <= budget;
        board.words.set_budget(std::numeric_limits<std::size_t>::max());
        const std::string text = board.load_text();
        ASSERT_TRUE(text == text_of(older) || text == text_of(newer)) << "budget " << budget;
        if (whole) {
            EXPECT_EQ(text, text_of(newer));
            break;
        }
    }
}

// A save in progress, piece by piece: no piece loads or stores more than the bound (the
// last one adds the header), a full table takes several, and a reset after any piece (the
// save never finished) leaves the previous table loadable; the finished save, the new one.
TEST(TableStore, ASaveInProgressIsBoundedAPieceAndAResetAfterAnyPieceKeepsTheTable) {
    Table previous, next;
    fill(previous, 60, 1);
    fill(next, 64, 2);
    Board board;
    ASSERT_EQ(board.store.save(previous), hal::Status::kOk);
    ASSERT_EQ(board.store.save(previous), hal::Status::kOk);  // both copies hold a table

    ASSERT_EQ(board.store.begin_save(next), hal::Status::kOk);
    EXPECT_TRUE(board.store.saving());
    EXPECT_EQ(board.store.begin_save(next), hal::Status::kNotReady);
    std::size_t pieces = 0;
    bool more = true;
    while (more) {
        const std::size_t loads = board.words.loaded();
        const std::size_t stores = board.words.stored() / 4;
        more = board.store.save_step();
        ++pieces;
        EXPECT_LE(board.words.loaded() - loads + board.words.stored() / 4 - stores,
                  kTableSaveWordsPerStep + kTableCopyHeaderWords + 1)
            << "piece " << pieces;
        const std::string loaded = board.load_text();
        if (more) {
            ASSERT_EQ(loaded, text_of(previous)) << "reset after piece " << pieces;
            EXPECT_EQ(board.store.generation(), 2u);
        }
    }
    EXPECT_GT(pieces, 4u);
    EXPECT_EQ(board.store.last_save(), hal::Status::kOk);
    EXPECT_EQ(board.store.generation(), 3u);
    EXPECT_EQ(board.load_text(), text_of(next));
    EXPECT_FALSE(board.store.save_step());
}

TEST(TableStore, RefusesWhatDoesNotFitAndLoadsOnlyIntoAnEmptyTable) {
    std::vector<std::uint32_t> memory(2 * (kTableCopyHeaderWords + 40), 0);
    std::vector<std::uint8_t> scratch(table_binary_capacity(64));
    TearingStore words(memory);
    TableStore store(words, scratch);
    Table small, big;
    fill(small, 2, 1);
    fill(big, 10, 1);  // 12 + 10 x 39 + 4 bytes: more than 40 words
    ASSERT_EQ(store.save(small), hal::Status::kOk);
    const std::vector<std::uint32_t> before = memory;
    EXPECT_EQ(store.save(big), hal::Status::kOverflow);
    EXPECT_EQ(memory, before);  // nothing was written

    Table loaded;
    ASSERT_EQ(store.load(loaded), hal::Status::kOk);
    EXPECT_EQ(text_of(loaded), text_of(small));
    EXPECT_EQ(store.load(loaded), hal::Status::kInvalidArgument);

    lrn::FixedStateTable<1> tiny;
    EXPECT_EQ(store.load(tiny), hal::Status::kOverflow);
    EXPECT_EQ(tiny.size(), 0u);

    std::vector<std::uint32_t> blank(memory.size(), 0);
    TearingStore blank_words(blank);
    TableStore never_saved(blank_words, scratch);
    Table empty;
    EXPECT_EQ(never_saved.load(empty), hal::Status::kNotReady);
}

}  // namespace
}  // namespace mitpar::firmware::learner

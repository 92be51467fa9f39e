#include "firmware/learner/table_store.hpp"

#include "learner/crc32.hpp"

namespace mitpar::firmware::learner {

namespace lrn = mitpar::learner;

namespace {

constexpr std::size_t kMagicWord = 0;
constexpr std::size_t kGenerationWord = 1;
constexpr std::size_t kLengthWord = 2;
constexpr std::size_t kBodyCrcWord = 3;
constexpr std::size_t kHeaderCrcWord = 4;
constexpr std::uint32_t kLastGeneration = 0xFFFFFFFFu;

std::uint32_t header_crc(std::uint32_t magic, std::uint32_t generation, std::uint32_t length,
                         std::uint32_t body_crc) {
    const std::uint32_t words[] = {magic, generation, length, body_crc};
    std::uint8_t bytes[sizeof(words)];
    for (std::size_t i = 0; i < 4; ++i) {
        bytes[4 * i] = static_cast<std::uint8_t>(words[i] >> 24);
        bytes[4 * i + 1] = static_cast<std::uint8_t>(words[i] >> 16);
        bytes[4 * i + 2] = static_cast<std::uint8_t>(words[i] >> 8);
        bytes[4 * i + 3] = static_cast<std::uint8_t>(words[i]);
    }
    return lrn::crc32(bytes, sizeof(bytes));
}

}  // namespace

TableStore::TableStore(WordStore& memory, std::span<std::uint8_t> scratch)
    : memory_(memory), scratch_(scratch) {}

std::size_t TableStore::body_capacity() const {
    const std::size_t words = copy_words();
    return words > kTableCopyHeaderWords ? 4 * (words - kTableCopyHeaderWords) : 0;
}

TableStore::Header TableStore::read_header(unsigned copy) const {
    const std::size_t base = copy * copy_words();
    Header h;
    if (body_capacity() == 0) {
        return h;
    }
    const std::uint32_t magic = memory_.load(base + kMagicWord);
    h.generation = memory_.load(base + kGenerationWord);
    h.length = memory_.load(base + kLengthWord);
    h.body_crc = memory_.load(base + kBodyCrcWord);
    const std::uint32_t check = memory_.load(base + kHeaderCrcWord);
    h.valid = magic == kTableCopyMagic && h.generation != 0 && h.length <= body_capacity() &&
              h.length <= scratch_.size() &&
              check == header_crc(magic, h.generation, h.length, h.body_crc);
    return h;
}

bool TableStore::read_body(unsigned copy, const Header& header) {
    const std::size_t base = copy * copy_words() + kTableCopyHeaderWords;
    std::uint32_t word = 0;
    for (std::size_t i = 0; i < header.length; ++i) {
        if (i % 4 == 0) {
            word = memory_.load(base + i / 4);
        }
        scratch_[i] = static_cast<std::uint8_t>(word >> (24 - 8 * (i % 4)));
    }
    return lrn::crc32(scratch_.data(), header.length) == header.body_crc;
}

hal::Status TableStore::save(const lrn::StateTable& table) {
    const hal::Status status = begin_save(table);
    if (status != hal::Status::kOk) {
        return status;
    }
    while (save_step()) {
    }
    return last_save_;
}

hal::Status TableStore::begin_save(const lrn::StateTable& table) {
    if (saving()) {
        return hal::Status::kNotReady;
    }
    if (lrn::table_binary_size(table) > body_capacity() ||
        lrn::table_binary_size(table) > scratch_.size()) {
        return hal::Status::kOverflow;
    }
    saving_ = &table;
    // The valid headers, the higher generation first; of two equal, copy A first.
    candidate_count_ = 0;
    for (unsigned copy = 0; copy < 2; ++copy) {
        const Header h = read_header(copy);
        if (!h.valid) {
            continue;
        }
        unsigned at = candidate_count_;
        if (at == 1 && h.generation > candidates_[0].generation) {
            candidates_[1] = candidates_[0];
            candidate_copy_[1] = candidate_copy_[0];
            at = 0;
        }
        candidates_[at] = h;
        candidate_copy_[at] = copy;
        ++candidate_count_;
    }
    newest_generation_ = 0;
    binary_begun_ = false;
    candidate_ = 0;
    offset_ = 0;
    crc_ = 0;
    phase_ = candidate_count_ > 0 ? Phase::kCheck : Phase::kSerialise;
    return hal::Status::kOk;
}

bool TableStore::save_step() {
    switch (phase_) {
        case Phase::kNone:
            return false;
        case Phase::kCheck:
            check_step();
            break;
        case Phase::kSerialise:
            serialise_step();
            break;
        case Phase::kBody:
            body_step();
            break;
        case Phase::kSeal:
            seal_step();
            break;
    }
    return saving();
}

// The newest good copy is the first candidate whose body passes its CRC; the save then
// goes over the other copy.
void TableStore::check_step() {
    const Header& h = candidates_[candidate_];
    const std::size_t base = candidate_copy_[candidate_] * copy_words() + kTableCopyHeaderWords;
    for (std::size_t n = 0; n < kTableSaveWordsPerStep && offset_ < h.length; ++n) {
        const std::uint32_t word = memory_.load(base + offset_ / 4);
        std::uint8_t bytes[4];
        std::size_t count = 0;
        for (; count < 4 && offset_ + count < h.length; ++count) {
            bytes[count] = static_cast<std::uint8_t>(word >> (24 - 8 * count));
        }
        crc_ = lrn::crc32(bytes, count, crc_);
        offset_ += count;
    }
    if (offset_ < h.length) {
        return;
    }
    if (crc_ == h.body_crc) {
        newest_generation_ = h.generation;
        newest_save_copy_ = candidate_copy_[candidate_];
        phase_ = Phase::kSerialise;
        return;
    }
    offset_ = 0;
    crc_ = 0;
    if (++candidate_ >= candidate_count_) {
        phase_ = Phase::kSerialise;  // no good copy: newest_generation_ stays 0
    }
}

void TableStore::serialise_step() {
    if (!binary_begun_) {
        binary_begun_ = true;
        if (binary_.begin(*saving_, scratch_.data(), scratch_.size()) != lrn::BinaryStatus::kOk) {
            finish(hal::Status::kOverflow);
        }
        return;
    }
    if (binary_.write_entries(kTableSaveEntriesPerStep)) {
        return;
    }
    length_ = binary_.written();
    if (length_ > body_capacity()) {
        finish(hal::Status::kOverflow);
        return;
    }
    target_ = newest_generation_ == 0 ? 0 : 1 - newest_save_copy_;
    // After the largest generation the count starts again at 1 (0 marks no copy); the other
    // copy, numbered higher, is retired once this one is whole, so load() takes this one.
    restart_ = newest_generation_ == kLastGeneration;
    target_generation_ = restart_ ? 1 : newest_generation_ + 1;
    offset_ = 0;
    crc_ = 0;
    memory_.store(target_ * copy_words() + kMagicWord, 0);
    phase_ = Phase::kBody;
}

void TableStore::body_step() {
    const std::size_t base = target_ * copy_words() + kTableCopyHeaderWords;
    const std::size_t begin = offset_;
    for (std::size_t n = 0; n < kTableSaveWordsPerStep && offset_ < length_; ++n) {
        std::uint32_t word = 0;
        for (std::size_t b = 0; b < 4; ++b) {
            const std::uint8_t byte = offset_ + b < length_ ? scratch_[offset_ + b] : 0;
            word |= static_cast<std::uint32_t>(byte) << (24 - 8 * b);
        }
        memory_.store(base + offset_ / 4, word);
        offset_ += 4;
    }
    const std::size_t end = offset_ < length_ ? offset_ : length_;
    crc_ = lrn::crc32(scratch_.data() + begin, end - begin, crc_);
    if (offset_ >= length_) {
        phase_ = Phase::kSeal;
    }
}

// Words 1..4, then the magic that makes the copy valid.
void TableStore::seal_step() {
    const std::size_t base = target_ * copy_words();
    const auto length32 = static_cast<std::uint32_t>(length_);
    memory_.store(base + kGenerationWord, target_generation_);
    memory_.store(base + kLengthWord, length32);
    memory_.store(base + kBodyCrcWord, crc_);
    memory_.store(base + kHeaderCrcWord,
                  header_crc(kTableCopyMagic, target_generation_, length32, crc_));
    memory_.store(base + kMagicWord, kTableCopyMagic);
    if (restart_) {
        memory_.store((1 - target_) * copy_words() + kMagicWord, 0);
    }
    generation_ = target_generation_;
    newest_copy_ = target_;
    finish(hal::Status::kOk);
}

void TableStore::finish(hal::Status status) {
    last_save_ = status;
    saving_ = nullptr;
    phase_ = Phase::kNone;
}

hal::Status TableStore::load(lrn::StateTable& table) {
    if (table.size() != 0) {
        return hal::Status::kInvalidArgument;
    }
    Header headers[2] = {read_header(0), read_header(1)};
    // Newest first; the older copy is the fallback.
    const unsigned first =
        headers[1].valid && (!headers[0].valid || headers[1].generation > headers[0].generation)
            ? 1
            : 0;
    hal::Status result = hal::Status::kNotReady;
    for (const unsigned copy : {first, 1 - first}) {
        if (!headers[copy].valid || !read_body(copy, headers[copy])) {
            continue;
        }
        const lrn::BinaryStatus status =
            lrn::read_table_binary(scratch_.data(), headers[copy].length, table);
        if (status == lrn::BinaryStatus::kOk) {
            generation_ = headers[copy].generation;
            newest_copy_ = copy;
            return hal::Status::kOk;
        }
        if (status == lrn::BinaryStatus::kTableFull) {
            result = hal::Status::kOverflow;
        }
    }
    generation_ = 0;
    return result;
}

}  // namespace mitpar::firmware::learner

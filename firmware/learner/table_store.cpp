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

void TableStore::find_newest() {
    generation_ = 0;
    for (unsigned copy = 0; copy < 2; ++copy) {
        const Header h = read_header(copy);
        if (h.valid && h.generation > generation_ && read_body(copy, h)) {
            generation_ = h.generation;
            newest_copy_ = copy;
        }
    }
}

hal::Status TableStore::save(const lrn::StateTable& table) {
    if (lrn::table_binary_size(table) > body_capacity() ||
        lrn::table_binary_size(table) > scratch_.size()) {
        return hal::Status::kOverflow;
    }
    // Bodies are checked too: a newest copy damaged since it was written must not make
    // the save overwrite the only good one.
    find_newest();
    std::size_t length = 0;
    if (lrn::write_table_binary(table, scratch_.data(), scratch_.size(), &length) !=
        lrn::BinaryStatus::kOk) {
        return hal::Status::kOverflow;
    }
    const unsigned target = generation_ == 0 ? 0 : 1 - newest_copy_;
    // After the largest generation the count starts again at 1 (0 marks no copy); the other
    // copy, numbered higher, is retired once this one is whole, so load() takes this one.
    const bool restart = generation_ == kLastGeneration;
    const std::uint32_t generation = restart ? 1 : generation_ + 1;
    const std::size_t base = target * copy_words();

    memory_.store(base + kMagicWord, 0);
    for (std::size_t i = 0; i < length; i += 4) {
        std::uint32_t word = 0;
        for (std::size_t b = 0; b < 4; ++b) {
            const std::uint8_t byte = i + b < length ? scratch_[i + b] : 0;
            word |= static_cast<std::uint32_t>(byte) << (24 - 8 * b);
        }
        memory_.store(base + kTableCopyHeaderWords + i / 4, word);
    }
    const std::uint32_t body_crc = lrn::crc32(scratch_.data(), length);
    const auto length32 = static_cast<std::uint32_t>(length);
    memory_.store(base + kGenerationWord, generation);
    memory_.store(base + kLengthWord, length32);
    memory_.store(base + kBodyCrcWord, body_crc);
    memory_.store(base + kHeaderCrcWord,
                  header_crc(kTableCopyMagic, generation, length32, body_crc));
    memory_.store(base + kMagicWord, kTableCopyMagic);
    if (restart) {
        memory_.store((1 - target) * copy_words() + kMagicWord, 0);
    }

    generation_ = generation;
    newest_copy_ = target;
    return hal::Status::kOk;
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

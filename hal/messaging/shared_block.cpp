#include "hal/messaging/shared_block.hpp"

#include "hal/messaging/crc32.hpp"
#include "hal/messaging/ring.hpp"
#include "hal/messaging/topic.hpp"

namespace mitpar::hal::messaging {
namespace {

constexpr std::size_t kMagicWord = 0;
constexpr std::size_t kVersionWord = 1;
constexpr std::size_t kByteOrderWord = 2;
constexpr std::size_t kOwnerWord = 3;
constexpr std::size_t kBlockWordsWord = 4;
constexpr std::size_t kCountWord = 5;
constexpr std::size_t kCrcWord = 6;

constexpr std::uint32_t byte_swapped(std::uint32_t word) {
    return (word >> 24) | ((word >> 8) & 0xFF00u) | ((word << 8) & 0xFF0000u) | (word << 24);
}

constexpr BlockResult fail(Status status, BlockError error) {
    return BlockResult{status, error};
}

std::size_t directory_end(std::size_t count) {
    return kBlockHeaderWords + count * kDirectoryEntryWords;
}

std::size_t channel_words(const ChannelSpec& spec) {
    return spec.kind == ChannelKind::kRing ? ring_words(spec.capacity, spec.max_payload_words)
                                           : topic_words(spec.max_payload_words);
}

bool valid_party(std::uint32_t party) {
    return party <= static_cast<std::uint32_t>(Party::kHost);
}

bool valid_spec(const ChannelSpec& spec) {
    if (spec.max_payload_words > kEnvelopeMaxPayloadWords ||
        !valid_party(static_cast<std::uint32_t>(spec.producer)) ||
        !valid_party(static_cast<std::uint32_t>(spec.consumer))) {
        return false;
    }
    if (spec.kind == ChannelKind::kTopic) {
        return true;
    }
    return spec.kind == ChannelKind::kRing && spec.capacity != 0 &&
           (spec.capacity & (spec.capacity - 1)) == 0 && spec.capacity <= kMaxRingCapacity;
}

std::uint32_t entry_word(const ChannelEntry& entry) {
    return (static_cast<std::uint32_t>(entry.id) << 16) |
           (static_cast<std::uint32_t>(entry.kind) << 8) |
           (static_cast<std::uint32_t>(entry.producer) << 4) |
           static_cast<std::uint32_t>(entry.consumer);
}

// Header and directory as stored, without the magic (stored after the CRC, checked by
// value) and the CRC word itself.
std::uint32_t directory_crc(const SharedWindow& window, std::size_t count) {
    Crc32 crc;
    for (std::size_t i = kMagicWord + 1; i < directory_end(count); ++i) {
        if (i != kCrcWord) {
            crc.add_word(window.load(i));
        }
    }
    return crc.value();
}

}  // namespace

const char* to_string(BlockError error) {
    switch (error) {
        case BlockError::kNone:
            return "ok";
        case BlockError::kWindowTooSmall:
            return "window too small";
        case BlockError::kBadMagic:
            return "bad magic (not formatted)";
        case BlockError::kWrongByteOrder:
            return "wrong byte order";
        case BlockError::kBadVersion:
            return "unsupported layout version";
        case BlockError::kBadDirectory:
            return "damaged header or directory";
        case BlockError::kBadSpec:
            return "invalid channel description";
        case BlockError::kNoSuchChannel:
            return "no such channel";
    }
    return "unknown block error";
}

std::size_t block_words(const ChannelSpec* specs, std::size_t count) {
    std::size_t words = directory_end(count);
    for (std::size_t i = 0; i < count; ++i) {
        words += channel_words(specs[i]);
    }
    return words;
}

BlockResult format_block(SharedWindow window, BoardId owner, const ChannelSpec* specs,
                         std::size_t count) {
    if (count > kMaxChannels || (specs == nullptr && count != 0)) {
        return fail(Status::kInvalidArgument, BlockError::kBadSpec);
    }
    for (std::size_t i = 0; i < count; ++i) {
        if (!valid_spec(specs[i])) {
            return fail(Status::kInvalidArgument, BlockError::kBadSpec);
        }
        for (std::size_t j = 0; j < i; ++j) {
            if (specs[j].id == specs[i].id) {
                return fail(Status::kInvalidArgument, BlockError::kBadSpec);
            }
        }
    }
    const std::size_t words = block_words(specs, count);
    if (window.words == nullptr || window.word_count < words) {
        return fail(Status::kOverflow, BlockError::kWindowTooSmall);
    }
    window.store(kMagicWord, 0);  // peers see "not formatted" until the end
    std::size_t offset = directory_end(count);
    for (std::size_t i = 0; i < count; ++i) {
        const ChannelSpec& spec = specs[i];
        const std::size_t size = channel_words(spec);
        const SharedWindow channel = window.slice(offset, size);
        const Status status = spec.kind == ChannelKind::kRing
                                  ? format_ring(channel, spec.capacity, spec.max_payload_words)
                                  : format_topic(channel, spec.max_payload_words);
        if (status != Status::kOk) {
            return fail(status, BlockError::kBadSpec);
        }
        const ChannelEntry entry{spec.id,
                                 spec.kind,
                                 spec.producer,
                                 spec.consumer,
                                 static_cast<std::uint32_t>(offset),
                                 static_cast<std::uint32_t>(size)};
        const std::size_t at = directory_end(i);
        window.store(at, entry_word(entry));
        window.store(at + 1, entry.offset);
        window.store(at + 2, entry.words);
        offset += size;
    }
    window.store(kVersionWord, kLayoutVersion);
    window.store(kByteOrderWord, kByteOrderMarker);
    window.store(kOwnerWord, index_of(owner));
    window.store(kBlockWordsWord, static_cast<std::uint32_t>(words));
    window.store(kCountWord, static_cast<std::uint32_t>(count));
    window.store(kCrcWord, directory_crc(window, count));
    window.store(kMagicWord, kBlockMagic);
    return BlockResult{};
}

BlockResult SharedBlock::attach(SharedWindow window) {
    count_ = 0;
    if (window.words == nullptr || window.word_count < kBlockHeaderWords) {
        return fail(Status::kInvalidArgument, BlockError::kWindowTooSmall);
    }
    const std::uint32_t magic = window.load(kMagicWord);
    const std::uint32_t marker = window.load(kByteOrderWord);
    if (magic == byte_swapped(kBlockMagic) || marker == byte_swapped(kByteOrderMarker)) {
        return fail(Status::kCorrupt, BlockError::kWrongByteOrder);
    }
    if (magic != kBlockMagic) {
        return fail(Status::kNotReady, BlockError::kBadMagic);
    }
    if (marker != kByteOrderMarker) {
        return fail(Status::kCorrupt, BlockError::kBadDirectory);
    }
    if (window.load(kVersionWord) != kLayoutVersion) {
        return fail(Status::kCorrupt, BlockError::kBadVersion);
    }
    const std::uint32_t words = window.load(kBlockWordsWord);
    const std::uint32_t count = window.load(kCountWord);
    const std::uint32_t owner = window.load(kOwnerWord);
    if (count > kMaxChannels || owner >= kBoardCount || words < directory_end(count)) {
        return fail(Status::kCorrupt, BlockError::kBadDirectory);
    }
    if (words > window.word_count) {
        return fail(Status::kInvalidArgument, BlockError::kWindowTooSmall);
    }
    if (directory_crc(window, count) != window.load(kCrcWord)) {
        return fail(Status::kCorrupt, BlockError::kBadDirectory);
    }
    ChannelEntry entries[kMaxChannels];
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t at = directory_end(i);
        const std::uint32_t head = window.load(at);
        ChannelEntry& entry = entries[i];
        entry.id = static_cast<std::uint16_t>(head >> 16);
        const std::uint32_t kind = (head >> 8) & 0xFFu;
        entry.kind = static_cast<ChannelKind>(kind);
        entry.producer = static_cast<Party>((head >> 4) & 0xFu);
        entry.consumer = static_cast<Party>(head & 0xFu);
        entry.offset = window.load(at + 1);
        entry.words = window.load(at + 2);
        const bool placed = entry.offset >= directory_end(count) && entry.offset <= words &&
                            entry.words <= words - entry.offset;
        if (!placed || entry.words == 0 ||
            (kind != static_cast<std::uint32_t>(ChannelKind::kRing) &&
             kind != static_cast<std::uint32_t>(ChannelKind::kTopic)) ||
            !valid_party((head >> 4) & 0xFu) || !valid_party(head & 0xFu)) {
            return fail(Status::kCorrupt, BlockError::kBadDirectory);
        }
    }
    window_ = window;
    owner_ = static_cast<BoardId>(owner);
    for (std::size_t i = 0; i < count; ++i) {
        entries_[i] = entries[i];
    }
    count_ = count;
    return BlockResult{};
}

BlockResult SharedBlock::channel(std::uint16_t id, ChannelKind kind, SharedWindow& out) const {
    for (std::size_t i = 0; i < count_; ++i) {
        if (entries_[i].id == id) {
            if (entries_[i].kind != kind) {
                return fail(Status::kInvalidArgument, BlockError::kNoSuchChannel);
            }
            out = window_.slice(entries_[i].offset, entries_[i].words);
            return BlockResult{};
        }
    }
    return fail(Status::kInvalidArgument, BlockError::kNoSuchChannel);
}

}  // namespace mitpar::hal::messaging

#include "learner/state_table.hpp"

namespace mitpar::learner {

namespace {

std::int16_t saturate16(std::int32_t v) {
    if (v > INT16_MAX) {
        return INT16_MAX;
    }
    if (v < INT16_MIN) {
        return INT16_MIN;
    }
    return static_cast<std::int16_t>(v);
}

// Unused index slots must be zero: keys compare all of them.
bool valid_key(const StateKey& key) {
    if (key.reserved != 0 || key.count == 0 || key.count > kMaxStateDimension) {
        return false;
    }
    for (std::size_t i = key.count; i < kMaxStateDimension; ++i) {
        if (key.index[i] != 0) {
            return false;
        }
    }
    return true;
}

struct KeyWords {
    std::uint32_t w[4];
};

constexpr std::uint32_t halves(std::uint16_t high, std::uint16_t low) {
    return std::uint32_t{high} << 16 | low;
}

// The key as four 32-bit words, its fields two halves to a word in order (count and
// reserved in the last low half): the same words on the board and the host whatever their
// byte order, and on the 68020 (big-endian) the first three are one long-word read each,
// where a copy of the key would be a call to memcpy.
std::uint32_t key_word(const StateKey& key, std::size_t w) {
    const auto low = w < 3 ? static_cast<std::uint16_t>(key.index[2 * w + 1])
                           : static_cast<std::uint16_t>(key.count << 8 | key.reserved);
    return halves(static_cast<std::uint16_t>(key.index[2 * w]), low);
}

KeyWords words_of(const StateKey& key) {
    return {{key_word(key, 0), key_word(key, 1), key_word(key, 2), key_word(key, 3)}};
}

// 32-bit arithmetic only, for the 68020, then a final mix so that neighbouring states
// spread out.
std::size_t slot_for(const KeyWords& k, std::size_t mask) {
    std::uint32_t h =
        k.w[0] * 0x9e3779b1u + k.w[1] * 0x85ebca77u + k.w[2] * 0xc2b2ae3du + k.w[3] * 0x27d4eb2fu;
    h ^= h >> 15;
    h *= 0x2c1b3c6du;
    h ^= h >> 12;
    return h & mask;
}

// A probe mostly meets other keys, which differ in their first word: it stops there.
bool holds(const StateKey& stored, const KeyWords& k) {
    return key_word(stored, 0) == k.w[0] && key_word(stored, 1) == k.w[1] &&
           key_word(stored, 2) == k.w[2] && key_word(stored, 3) == k.w[3];
}

}  // namespace

StateTable::StateTable(StateEntry* entries, std::uint32_t* slots, std::size_t capacity,
                       std::size_t slot_count)
    : entries_(entries), slots_(slots), capacity_(capacity), slot_mask_(slot_count - 1) {}

// The slot holding `key`, or the empty slot where it would go.
std::size_t StateTable::probe(const StateKey& key) const {
    const KeyWords k = words_of(key);
    std::size_t s = slot_for(k, slot_mask_);
    while (slots_[s] != 0 && !holds(entries_[slots_[s] - 1].key, k)) {
        s = (s + 1) & slot_mask_;
    }
    return s;
}

// No key check here: an invalid key matches no stored (valid) key.
const StateEntry* StateTable::find(const StateKey& key) const {
    const std::uint32_t e = slots_[probe(key)];
    return e == 0 ? nullptr : &entries_[e - 1];
}

TableStatus StateTable::record_distance(const StateKey& key, std::int32_t distance, bool* was_new) {
    if (was_new != nullptr) {
        *was_new = false;
    }
    const std::size_t s = probe(key);
    if (slots_[s] != 0) {
        StateEntry& entry = entries_[slots_[s] - 1];
        entry.distance[entry.visits % kSavedMoves] = saturate16(distance);
        if (entry.visits != UINT32_MAX) {
            ++entry.visits;
        }
        return TableStatus::kOk;
    }
    if (!valid_key(key)) {
        return TableStatus::kInvalidKey;
    }
    if (full()) {
        return TableStatus::kFull;
    }
    StateEntry& entry = entries_[size_];
    entry = StateEntry{};
    entry.key = key;
    entry.distance[0] = saturate16(distance);
    entry.visits = 1;
    slots_[s] = static_cast<std::uint32_t>(++size_);
    if (was_new != nullptr) {
        *was_new = true;
    }
    return TableStatus::kOk;
}

TableStatus StateTable::insert_entry(const StateEntry& entry) {
    if (!valid_key(entry.key)) {
        return TableStatus::kInvalidKey;
    }
    if (entry.visits == 0) {
        return TableStatus::kZeroVisits;
    }
    const std::size_t s = probe(entry.key);
    if (slots_[s] != 0) {
        return TableStatus::kDuplicate;
    }
    if (full()) {
        return TableStatus::kFull;
    }
    entries_[size_] = entry;
    slots_[s] = static_cast<std::uint32_t>(++size_);
    return TableStatus::kOk;
}

void StateTable::truncate(std::size_t size) {
    if (size > size_) {
        return;
    }
    for (std::size_t s = 0; s <= slot_mask_; ++s) {
        slots_[s] = 0;
    }
    size_ = 0;
    // Rebuild the hash over the survivors (their keys are known to be distinct).
    for (std::size_t i = 0; i < size; ++i) {
        slots_[probe(entries_[i].key)] = static_cast<std::uint32_t>(++size_);
    }
}

}  // namespace mitpar::learner

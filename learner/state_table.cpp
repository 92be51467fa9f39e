#include "learner/state_table.hpp"

#include <cstring>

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

KeyWords words_of(const StateKey& key) {
    KeyWords k;
    std::memcpy(k.w, &key, sizeof k.w);
    return k;
}

}  // namespace

StateTable::StateTable(StateEntry* entries, std::uint32_t* slots, std::size_t capacity,
                       std::size_t slot_count)
    : entries_(entries), slots_(slots), capacity_(capacity), slot_mask_(slot_count - 1) {}

// The key as four 32-bit words (32-bit arithmetic only, for the 68020), then a final
// mix so that neighbouring states spread out.
std::size_t StateTable::slot_of(const StateKey& key) const {
    const KeyWords k = words_of(key);
    std::uint32_t h =
        k.w[0] * 0x9e3779b1u + k.w[1] * 0x85ebca77u + k.w[2] * 0xc2b2ae3du + k.w[3] * 0x27d4eb2fu;
    h ^= h >> 15;
    h *= 0x2c1b3c6du;
    h ^= h >> 12;
    return h & slot_mask_;
}

namespace {

bool same_key(const StateKey& a, const StateKey& b) {
    const KeyWords x = words_of(a), y = words_of(b);
    return ((x.w[0] ^ y.w[0]) | (x.w[1] ^ y.w[1]) | (x.w[2] ^ y.w[2]) | (x.w[3] ^ y.w[3])) == 0;
}

}  // namespace

// The slot holding `key`, or the empty slot where it would go.
std::size_t StateTable::probe(const StateKey& key) const {
    std::size_t s = slot_of(key);
    while (slots_[s] != 0 && !same_key(entries_[slots_[s] - 1].key, key)) {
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

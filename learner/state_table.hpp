#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "learner/state_space.hpp"

namespace mitpar::learner {

// Figure 2.5: ten saved distances per state (NUMBER_OF_SAVED_MOVES).
inline constexpr std::size_t kSavedMoves = 10;
// Firmware table capacity: 4,096 states (the thesis saw at most ~300, Test3 252).
inline constexpr std::size_t kDefaultTableCapacity = 4096;

// One row of Figure 2.5. distance[] is a ring written at slot (visits mod 10) before the
// visit count is incremented, exactly as insert_new_data stores it; unused slots are 0.
struct StateEntry {
    StateKey key;
    std::array<std::int16_t, kSavedMoves> distance{};
    std::uint32_t visits = 0;
};

enum class TableStatus : std::uint8_t {
    kOk,
    kFull,        // the state is new and there is no room: nothing was changed
    kInvalidKey,  // no indices, or more than kMaxStateDimension
    kDuplicate,   // insert_entry of a state already stored
    kZeroVisits,  // insert_entry of a row with no visits (0 is the thesis' end marker)
};

// The state list of Appendix D with expected O(1) lookup (open addressing over the
// entries, which stay in insertion order for dumps). Storage is supplied by
// FixedStateTable<N>, so every algorithm works on StateTable& whatever the capacity.
class StateTable {
  public:
    StateTable(const StateTable&) = delete;
    StateTable& operator=(const StateTable&) = delete;

    std::size_t size() const { return size_; }
    std::size_t capacity() const { return capacity_; }
    bool full() const { return size_ == capacity_; }

    // Entry i in insertion order; i < size().
    const StateEntry& at(std::size_t i) const { return entries_[i]; }
    const StateEntry* find(const StateKey& key) const;

    // Appendix D insert_new_data for one branch point: a known state gets the distance in
    // ring slot visits mod 10, a new one is appended with the distance in slot 0 and one
    // visit. Distances beyond int16 saturate. *was_new (optional) tells which happened.
    TableStatus record_distance(const StateKey& key, std::int32_t distance,
                                bool* was_new = nullptr);

    // Append a whole row (used by the persistence formats).
    TableStatus insert_entry(const StateEntry& entry);

    // Drop the entries from index `size` on (undoes a failed load).
    void truncate(std::size_t size);
    void clear() { truncate(0); }

  protected:
    StateTable(StateEntry* entries, std::uint32_t* slots, std::size_t capacity,
               std::size_t slot_count);
    ~StateTable() = default;

  private:
    std::size_t probe(const StateKey& key) const;

    StateEntry* entries_;
    std::uint32_t* slots_;  // entry index + 1; 0 marks an empty slot
    std::size_t capacity_;
    std::size_t slot_mask_;
    std::size_t size_ = 0;
};

namespace detail {
constexpr std::size_t slot_count_for(std::size_t capacity) {
    std::size_t n = 1;
    while (n < 2 * capacity) {
        n *= 2;
    }
    return n;
}

template <std::size_t Capacity>
struct TableStorage {
    std::array<StateEntry, Capacity> entries{};
    std::array<std::uint32_t, slot_count_for(Capacity)> slots{};
};
}  // namespace detail

// A table with its storage (a base, so it exists before StateTable points at it); the
// hash keeps a load factor of at most 1/2.
template <std::size_t Capacity>
class FixedStateTable : private detail::TableStorage<Capacity>, public StateTable {
    static_assert(Capacity > 0 && Capacity < 0x7fffffffu);
    using Storage = detail::TableStorage<Capacity>;

  public:
    FixedStateTable()
        : Storage(),
          StateTable(Storage::entries.data(), Storage::slots.data(), Capacity,
                     detail::slot_count_for(Capacity)) {}
};

using LearnerStateTable = FixedStateTable<kDefaultTableCapacity>;

}  // namespace mitpar::learner

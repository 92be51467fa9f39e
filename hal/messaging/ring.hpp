// Single-producer / single-consumer ring of fixed-size envelope slots in a shared window
// (slots addressed by index, as RTEMS's shared-memory driver addresses its envelopes).
// Layout in words:
//
//   0  head         written only by the producer   \  guarded index: low half the
//   1  tail         written only by the consumer   /  counter, high half its complement
//   2  capacity     slots, a power of two <= kMaxRingCapacity (written at format)
//   3  slot_words   envelope words per slot (written at format)
//   4… slots
//
// head and tail are free-running 16-bit counters, so all `capacity` slots are usable.
// The complement half makes a torn control word (a D32 store split into two D16
// cycles) visible: the reader keeps its last good value, which is always safe since
// head and tail only move forward. The producer fills a slot (payload first, sequence
// last) and publishes head last; the consumer reads head, copies the slot, checks it
// and only then advances tail.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/messaging/envelope.hpp"
#include "hal/shared_window.hpp"
#include "hal/status.hpp"

namespace mitpar::hal::messaging {

inline constexpr std::size_t kRingHeadWord = 0;
inline constexpr std::size_t kRingTailWord = 1;
inline constexpr std::size_t kRingCapacityWord = 2;
inline constexpr std::size_t kRingSlotWordsWord = 3;
inline constexpr std::size_t kRingControlWords = 4;
inline constexpr std::uint32_t kMaxRingCapacity = 4096;

constexpr std::uint32_t guard_index(std::uint16_t index) {
    return (static_cast<std::uint32_t>(static_cast<std::uint16_t>(~index)) << 16) | index;
}
constexpr bool unguard_index(std::uint32_t word, std::uint16_t& index) {
    index = static_cast<std::uint16_t>(word);
    return static_cast<std::uint16_t>(word >> 16) == static_cast<std::uint16_t>(~index);
}

constexpr std::size_t ring_words(std::uint32_t capacity, std::size_t max_payload_words) {
    return kRingControlWords + capacity * envelope_words(max_payload_words);
}

struct RingGeometry {
    std::uint32_t capacity = 0;
    std::uint32_t slot_words = 0;
    std::size_t max_payload_words() const { return slot_words - kEnvelopeOverheadWords; }
};

// Done once by the window's owner at boot, before any peer attaches: zeroes the slots
// (a zero header is never valid) and sets head = tail = 0.
Status format_ring(SharedWindow window, std::uint32_t capacity, std::size_t max_payload_words);
// Reads and checks the geometry a format left (kCorrupt if implausible or too big).
Status read_ring_geometry(SharedWindow window, RingGeometry& out);

// What both ends keep: the ring, its geometry and their own views of head and tail.
class RingEnd {
  public:
    const RingGeometry& geometry() const { return geometry_; }

  protected:
    // Reads the geometry and a consistent head/tail pair (kNotReady if torn).
    Status attach_end(SharedWindow window);

    SharedWindow window_{};
    RingGeometry geometry_{};
    // Each end owns one counter and keeps the last good value it read of the other's.
    std::uint16_t head_ = 0;
    std::uint16_t tail_ = 0;
    bool attached_ = false;
};

struct ProducerStats {
    std::uint32_t sent = 0;
    std::uint32_t overflows = 0;        // push refused: ring full
    std::uint32_t torn_tail_reads = 0;  // tail halves disagreed; the older tail was kept
    std::uint32_t bad_tail = 0;         // tail outside [old tail, head]: control damaged
};

class RingProducer : public RingEnd {
  public:
    // Checks the geometry and picks up head, tail and the next sequence number from the
    // ring itself, so a producer that restarts continues where it left off.
    Status attach(SharedWindow window);
    // kOk, kOverflow (full: nothing written, nothing queued damaged), kInvalidArgument
    // (too long for the slots), kNotReady (not attached), kCorrupt (tail damaged).
    Status push(std::uint16_t type, const std::uint32_t* payload, std::uint16_t length);
    // Slots free as of the last read of tail (re-reads it).
    std::uint32_t free_slots();
    const ProducerStats& stats() const { return stats_; }
    std::uint32_t next_sequence() const { return next_sequence_; }

  private:
    Status refresh_tail();

    std::uint32_t next_sequence_ = 1;
    ProducerStats stats_{};
};

struct ConsumerStats {
    std::uint32_t delivered = 0;
    std::uint32_t corrupt = 0;          // slots failing header/length/CRC: dropped
    std::uint32_t duplicates = 0;       // sequence not newer than the last delivered: dropped
    std::uint32_t gaps = 0;             // sequence jumps (the message itself is delivered)
    std::uint32_t lost = 0;             // messages missing across all gaps
    std::uint32_t torn_head_reads = 0;  // head halves disagreed; retried on the next poll
    std::uint32_t bad_head = 0;         // head more than capacity ahead of tail
};

class RingConsumer : public RingEnd {
  public:
    // Checks the geometry; picks up tail and, from the last consumed slot, the next
    // expected sequence number (a fresh ring syncs on its first message).
    Status attach(SharedWindow window);
    // kOk: `out` holds a verified message. kNotReady: nothing (new) to read.
    // kCorrupt: a slot was rejected and skipped (see stats) or head is damaged; poll again.
    Status pop(Message& out);
    // Pops up to `budget` slots (bounded work per tick), hands each good message to
    // handler(const Message&) and returns how many it handed over.
    template <typename Handler>
    unsigned drain(Handler&& handler, unsigned budget) {
        // Mostly there is nothing new: settle that first.
        if (budget == 0 || !has_news()) {
            return 0;
        }
        unsigned delivered = 0;
        for (unsigned i = 0; i < budget; ++i) {
            const Status status = pop(drained_);
            if (status == Status::kNotReady || (status == Status::kCorrupt && head_damaged_)) {
                break;
            }
            if (status == Status::kOk) {
                handler(static_cast<const Message&>(drained_));
                ++delivered;
            }
        }
        return delivered;
    }
    // Slots published but not yet consumed, as of the last read of head.
    std::uint32_t pending() const { return static_cast<std::uint16_t>(head_ - tail_); }
    const ConsumerStats& stats() const { return stats_; }

  private:
    Status refresh_head();
    // What pop() finds first: true if a slot is published (the next pop reads it), false
    // where pop() would give kNotReady or kCorrupt with a damaged head (drain stops).
    bool has_news() {
        return attached_ && (head_ != tail_ || (refresh_head() == Status::kOk && head_ != tail_));
    }

    std::uint32_t expected_sequence_ = 0;
    bool synced_ = false;
    bool head_damaged_ = false;
    ConsumerStats stats_{};
    // drain()'s buffer, kept, not rebuilt (zeroed) on every drain: clearing a Message's
    // room costs more than most messages it carries.
    Message drained_{};
};

}  // namespace mitpar::hal::messaging

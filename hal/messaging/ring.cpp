#include "hal/messaging/ring.hpp"

#include "hal/messaging/fence.hpp"

namespace mitpar::hal::messaging {
namespace {

constexpr bool is_power_of_two(std::uint32_t value) {
    return value != 0 && (value & (value - 1)) == 0;
}

std::uint16_t distance(std::uint16_t from, std::uint16_t to) {
    return static_cast<std::uint16_t>(to - from);
}

SharedWindow slot_window(const SharedWindow& ring, const RingGeometry& geometry,
                         std::uint16_t index) {
    const std::size_t slot = index & (geometry.capacity - 1);
    return ring.slice(kRingControlWords + slot * geometry.slot_words, geometry.slot_words);
}

// The envelope in the slot before `index`, if it is a good one (a restart picks up
// the sequence from there).
bool last_sequence(const SharedWindow& ring, const RingGeometry& geometry, std::uint16_t index,
                   std::uint32_t& sequence) {
    Message message;
    if (read_envelope(slot_window(ring, geometry, static_cast<std::uint16_t>(index - 1)),
                      message) != Status::kOk) {
        return false;
    }
    sequence = message.sequence;
    return true;
}

}  // namespace

Status format_ring(SharedWindow window, std::uint32_t capacity, std::size_t max_payload_words) {
    if (!is_power_of_two(capacity) || capacity > kMaxRingCapacity ||
        max_payload_words > kEnvelopeMaxPayloadWords) {
        return Status::kInvalidArgument;
    }
    const std::size_t words = ring_words(capacity, max_payload_words);
    if (window.words == nullptr || window.word_count < words) {
        return Status::kOverflow;
    }
    for (std::size_t i = kRingControlWords; i < words; ++i) {
        window.store(i, 0);
    }
    window.store(kRingCapacityWord, capacity);
    window.store(kRingSlotWordsWord, static_cast<std::uint32_t>(envelope_words(max_payload_words)));
    window.store(kRingTailWord, guard_index(0));
    window.store(kRingHeadWord, guard_index(0));
    return Status::kOk;
}

Status read_ring_geometry(SharedWindow window, RingGeometry& out) {
    if (window.words == nullptr || window.word_count < kRingControlWords) {
        return Status::kCorrupt;
    }
    out.capacity = window.load(kRingCapacityWord);
    out.slot_words = window.load(kRingSlotWordsWord);
    if (!is_power_of_two(out.capacity) || out.capacity > kMaxRingCapacity ||
        out.slot_words < kEnvelopeOverheadWords ||
        out.slot_words > envelope_words(kEnvelopeMaxPayloadWords) ||
        window.word_count < kRingControlWords + out.capacity * out.slot_words) {
        return Status::kCorrupt;
    }
    return Status::kOk;
}

Status RingEnd::attach_end(SharedWindow window) {
    attached_ = false;
    RingGeometry geometry;
    if (const Status status = read_ring_geometry(window, geometry); status != Status::kOk) {
        return status;
    }
    std::uint16_t head = 0;
    std::uint16_t tail = 0;
    if (!unguard_index(window.load(kRingHeadWord), head) ||
        !unguard_index(window.load(kRingTailWord), tail)) {
        return Status::kNotReady;  // torn read: try again
    }
    if (distance(tail, head) > geometry.capacity) {
        return Status::kCorrupt;
    }
    window_ = window;
    geometry_ = geometry;
    head_ = head;
    tail_ = tail;
    return Status::kOk;
}

// ---- producer ---------------------------------------------------------------------------

Status RingProducer::attach(SharedWindow window) {
    if (const Status status = attach_end(window); status != Status::kOk) {
        return status;
    }
    std::uint32_t last = 0;
    next_sequence_ = last_sequence(window_, geometry_, head_, last) ? last + 1 : 1;
    attached_ = true;
    return Status::kOk;
}

Status RingProducer::refresh_tail() {
    std::uint16_t tail = 0;
    if (!unguard_index(window_.load(kRingTailWord), tail)) {
        ++stats_.torn_tail_reads;
        return Status::kOk;  // the older tail is a safe under-estimate of free space
    }
    if (distance(tail_, tail) > distance(tail_, head_)) {
        ++stats_.bad_tail;
        return Status::kCorrupt;
    }
    tail_ = tail;
    return Status::kOk;
}

std::uint32_t RingProducer::free_slots() {
    if (!attached_ || refresh_tail() != Status::kOk) {
        return 0;
    }
    return geometry_.capacity - distance(tail_, head_);
}

Status RingProducer::push(std::uint16_t type, const std::uint32_t* payload, std::uint16_t length) {
    if (!attached_) {
        return Status::kNotReady;
    }
    if (length > geometry_.max_payload_words() || (payload == nullptr && length != 0)) {
        return Status::kInvalidArgument;
    }
    // Tail lives across the bus: read it only when the cached value says full.
    if (distance(tail_, head_) >= geometry_.capacity) {
        if (const Status status = refresh_tail(); status != Status::kOk) {
            return status;
        }
        if (distance(tail_, head_) >= geometry_.capacity) {
            ++stats_.overflows;
            return Status::kOverflow;
        }
    }
    const Status written = write_envelope(slot_window(window_, geometry_, head_), type,
                                          next_sequence_, payload, length);
    if (written != Status::kOk) {
        return written;
    }
    head_ = static_cast<std::uint16_t>(head_ + 1);
    publish_fence();
    window_.store(kRingHeadWord, guard_index(head_));
    ++next_sequence_;
    ++stats_.sent;
    return Status::kOk;
}

// ---- consumer ---------------------------------------------------------------------------

Status RingConsumer::attach(SharedWindow window) {
    if (const Status status = attach_end(window); status != Status::kOk) {
        return status;
    }
    // The slot before tail holds the last message consumed, unless the ring is full: then
    // the producer has refilled it with the newest, and the consumer syncs on the first
    // message it reads, as on a fresh ring.
    std::uint32_t last = 0;
    synced_ = distance(tail_, head_) < geometry_.capacity &&
              last_sequence(window_, geometry_, tail_, last);
    expected_sequence_ = last + 1;
    head_damaged_ = false;
    attached_ = true;
    return Status::kOk;
}

Status RingConsumer::refresh_head() {
    std::uint16_t head = 0;
    if (!unguard_index(window_.load(kRingHeadWord), head)) {
        ++stats_.torn_head_reads;
        return Status::kNotReady;
    }
    if (distance(tail_, head) > geometry_.capacity) {
        ++stats_.bad_head;
        head_damaged_ = true;
        return Status::kCorrupt;
    }
    head_damaged_ = false;
    head_ = head;
    return Status::kOk;
}

Status RingConsumer::pop(Message& out) {
    if (!attached_) {
        return Status::kNotReady;
    }
    if (head_ == tail_) {
        if (const Status status = refresh_head(); status != Status::kOk) {
            return status;
        }
        if (head_ == tail_) {
            return Status::kNotReady;
        }
    }
    consume_fence();
    const Status verdict = read_envelope(slot_window(window_, geometry_, tail_), out);
    // The slot is copied: hand it back to the producer whatever the verdict, so one bad
    // slot cannot block the channel.
    tail_ = static_cast<std::uint16_t>(tail_ + 1);
    window_.store(kRingTailWord, guard_index(tail_));
    if (verdict != Status::kOk) {
        ++stats_.corrupt;
        return Status::kCorrupt;
    }
    if (synced_) {
        const auto ahead = static_cast<std::int32_t>(out.sequence - expected_sequence_);
        if (ahead < 0) {
            ++stats_.duplicates;
            return Status::kCorrupt;
        }
        if (ahead > 0) {
            ++stats_.gaps;
            stats_.lost += static_cast<std::uint32_t>(ahead);
        }
    }
    synced_ = true;
    expected_sequence_ = out.sequence + 1;
    ++stats_.delivered;
    return Status::kOk;
}

}  // namespace mitpar::hal::messaging

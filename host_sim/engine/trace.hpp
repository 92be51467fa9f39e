// The run's event log: every event mixed into a 64-bit hash a word at a time (cheap
// enough to keep on always), and optionally kept in full for a test or a tool to print.
// Same seed, same configuration -> the same hash, byte for byte.
#pragma once

#include <cstdint>
#include <ostream>
#include <vector>

#include "host_sim/engine/sim_time.hpp"

namespace mitpar::engine {

enum class TraceKind : std::uint8_t {
    kStart,       // board: image started; value: its status
    kPlantStep,   // value: digest of encoder positions and JR3 words
    kInterrupt,   // board; value: route index in board::cage::kIrqRoutes
    kBackground,  // board; value: the image's progress after the pass
    kFault,       // board (or target); value: fault kind
    kCorruption,  // board of the window; value: word index << 8 | bit
    kImage,       // board; value: whatever an image chose to log
};

struct TraceEvent {
    SimTime time;
    TraceKind kind;
    std::uint8_t board;
    std::uint64_t value;

    friend bool operator==(const TraceEvent&, const TraceEvent&) = default;
};

std::ostream& operator<<(std::ostream& out, const TraceEvent& event);

class Trace {
  public:
    void keep_events(bool keep) { keep_ = keep; }

    void add(SimTime time, TraceKind kind, unsigned board, std::uint64_t value) {
        // Kind and board above the time's bits (a run would need 78 hours of simulated time
        // to reach bit 48): one word for all three, still one-to-one.
        mix(time ^ (static_cast<std::uint64_t>(kind) << 56) ^ (std::uint64_t{board} << 48));
        mix(value);
        ++count_;
        if (keep_) {
            events_.push_back({time, kind, static_cast<std::uint8_t>(board), value});
        }
    }

    std::uint64_t hash() const { return hash_; }
    std::uint64_t count() const { return count_; }
    const std::vector<TraceEvent>& events() const { return events_; }

  private:
    // Byte-wise FNV-1a cost 24 dependent multiplies an event, a tenth of a series' run;
    // this is two.
    void mix(std::uint64_t v) {
        hash_ = (hash_ ^ v) * 0x9E3779B97F4A7C15ULL;
        hash_ ^= hash_ >> 29;
    }

    std::uint64_t hash_ = 0xCBF29CE484222325ULL;
    std::uint64_t count_ = 0;
    bool keep_ = false;
    std::vector<TraceEvent> events_;
};

}  // namespace mitpar::engine

// Latest-value topics (servo status, heartbeats): one writer overwrites a single record,
// readers take the newest value and learn how many they missed (PX4 uORB generations).
// Layout in words:
//
//   0   generation  odd while the writer is mid-update, even when done, 0 = never written
//   1…  envelope    see envelope.hpp; its sequence word repeats the even generation
//
// A seqlock built from single-writer word stores only: the writer stores generation+1,
// the envelope, then generation+2. A reader that sees the same even generation before
// and after its copy, and a good envelope carrying that generation, has a whole value.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/messaging/envelope.hpp"
#include "hal/shared_window.hpp"
#include "hal/status.hpp"

namespace mitpar::hal::messaging {

inline constexpr std::size_t kTopicGenerationWord = 0;
inline constexpr std::size_t kTopicEnvelopeWord = 1;

constexpr std::size_t topic_words(std::size_t max_payload_words) {
    return kTopicEnvelopeWord + envelope_words(max_payload_words);
}

// By the window's owner at boot: zeroes the record (generation 0, no valid envelope).
Status format_topic(SharedWindow window, std::size_t max_payload_words);

class TopicWriter {
  public:
    // Continues from the generation in the record (a writer that died mid-update left it
    // odd: the next update simply completes past it).
    Status attach(SharedWindow window);
    // kOk, kInvalidArgument (payload too long for the record), kNotReady (not attached).
    Status publish(std::uint16_t type, const std::uint32_t* payload, std::uint16_t length);
    std::uint32_t generation() const { return generation_; }

  private:
    SharedWindow window_{};
    std::uint32_t generation_ = 0;
    bool attached_ = false;
};

struct TopicUpdate {
    std::uint32_t generation = 0;
    std::uint32_t updates = 0;  // publishes since the previous good read (0: same value)
    std::uint32_t missed = 0;   // of those, values this reader never saw
};

struct TopicReaderStats {
    std::uint32_t reads = 0;     // good reads
    std::uint32_t retries = 0;   // copies discarded because the writer was active
    std::uint32_t busy = 0;      // reads given up after kMaxAttempts (kNotReady)
    std::uint32_t corrupt = 0;   // stable record failing its checks (kCorrupt)
    std::uint32_t missed = 0;    // total values missed
    std::uint32_t restarts = 0;  // generation went backwards (writer re-formatted)
};

class TopicReader {
  public:
    static constexpr unsigned kMaxAttempts = 4;

    Status attach(SharedWindow window);
    // kOk: `out` is the newest verified value, `update` says how new. kNotReady: never
    // written, or the writer stayed mid-update for kMaxAttempts copies. kCorrupt: the
    // record is stable but fails its checks; nothing is handed over.
    Status read(Message& out, TopicUpdate& update);
    // One word, not the record: false while the generation is the one last read kOk, so
    // a read could only hand over the same value again (updates 0). A reader that acts on
    // updates alone asks this first and leaves the record alone over the bus.
    bool has_news() const {
        return attached_ && window_.load(kTopicGenerationWord) != last_generation_;
    }
    const TopicReaderStats& stats() const { return stats_; }

  private:
    SharedWindow window_{};
    std::uint32_t last_generation_ = 0;
    bool attached_ = false;
    TopicReaderStats stats_{};
    VerifiedEnvelope verified_{};
};

}  // namespace mitpar::hal::messaging

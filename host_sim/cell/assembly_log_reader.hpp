// The host's end of the learner's assembly log: the kAssemblyLog ring on the memory board
// (firmware/protocol/cell_channels.hpp), read as the Unix host reads it, through its own view
// of the board (Party::kHost). The learner formats the board at its start; until then the
// reader keeps trying to attach. Every verified message is decoded and handed on.
#pragma once

#include <cstdint>

#include "firmware/protocol/messages.hpp"
#include "hal/messaging/ring.hpp"
#include "hal/messaging/shared_block.hpp"
#include "hal/shared_window.hpp"

namespace mitpar::cell {

class AssemblyLogListener {
  public:
    virtual void on_assembly(const protocol::AssemblyRecord& record) = 0;
    virtual void on_branch_point(const protocol::BranchPointRecord& point) = 0;
    // The learner's `probe` (firmware/protocol/messages.hpp ProbeRecord); a series has
    // no use for it.
    virtual void on_probe(const protocol::ProbeRecord& /*record*/) {}

  protected:
    ~AssemblyLogListener() = default;
};

struct AssemblyLogStats {
    std::uint32_t records = 0;
    std::uint32_t branch_points = 0;
    std::uint32_t probe_records = 0;
    std::uint32_t undecodable = 0;  // verified by the ring but not a valid log message
    std::uint32_t attach_attempts = 0;
};

class AssemblyLogReader {
  public:
    explicit AssemblyLogReader(hal::SharedWindow memory_board) : board_(memory_board) {}

    // Attaches if it can, then drains everything waiting. Returns the messages handed on.
    unsigned poll(AssemblyLogListener& listener);
    // True when the ring's head moved since the last drain: one word read, cheap enough to
    // ask after every simulated instant (inline: it is asked after every one).
    bool news() const {
        if (!attached_) {
            return board_.load(0) == hal::messaging::kBlockMagic;
        }
        return ring_window_.load(hal::messaging::kRingHeadWord) != last_head_word_;
    }
    bool attached() const { return attached_; }
    const AssemblyLogStats& stats() const { return stats_; }
    const hal::messaging::ConsumerStats& ring_stats() const { return ring_.stats(); }

  private:
    bool attach();

    hal::SharedWindow board_;
    hal::SharedWindow ring_window_{};
    hal::messaging::RingConsumer ring_{};
    bool attached_ = false;
    std::uint32_t last_head_word_ = 0;
    AssemblyLogStats stats_{};
};

}  // namespace mitpar::cell

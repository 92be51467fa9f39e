// The learner image: the series service (learner_service.hpp) on the learner board's
// platform and the cell's channels (firmware/protocol/cell_channels.hpp), the table kept on the
// memory board, and the operator console.
//
// Memory board layout (words): the shared block with the assembly log (kMemoryBoard),
// formatted by this image at boot, then the TableStore's A/B copies, which formatting
// leaves alone so the learned table survives a reboot of the learner.
//
// Contexts (host_sim/engine/image_runner.hpp): no tick of its own; on_doorbell() only
// counts. run_background_once() does everything: attach retries, the servo status
// topic (read before the rings, so a move's measured pose is known before its Settled),
// the receive rings, the peers' heartbeats (a board silent for heartbeat_timeout ends
// the series: the cell needs the operator), the service's tick (its own heartbeat), the
// console.
#pragma once

#include <cstddef>
#include <cstdint>

#include "firmware/common/image_contract.hpp"
#include "firmware/common/links.hpp"
#include "firmware/learner/learner_console.hpp"
#include "firmware/learner/learner_outputs.hpp"
#include "firmware/learner/learner_service.hpp"
#include "firmware/learner/table_store.hpp"
#include "firmware/learner/word_store.hpp"
#include "firmware/protocol/messages.hpp"
#include "hal/messaging/channel.hpp"
#include "hal/platform.hpp"
#include "hal/status.hpp"
#include "hal/time.hpp"
#include "learner/state_table.hpp"

namespace mitpar::firmware::learner {

inline constexpr std::size_t kLearnedStates = mitpar::learner::kDefaultTableCapacity;

struct LearnerImageConfig {
    hal::Microseconds attach_period = 10'000;
    hal::Microseconds heartbeat_timeout = 200'000;  // servo and force_io
    unsigned drain_budget = 8;
};

struct LearnerImageCounters {
    std::uint32_t bad_messages = 0;
    std::uint32_t doorbells = 0;
    std::uint32_t peers_lost = 0;
    hal::Status restore = hal::Status::kNotReady;  // the table restore at start
};

class LearnerImage {
  public:
    explicit LearnerImage(hal::LearnerPlatform& platform, const LearnerImageConfig& config = {});
    LearnerImage(const LearnerImage&) = delete;
    LearnerImage& operator=(const LearnerImage&) = delete;

    hal::Status start();
    hal::Microseconds tick_period() const { return 0; }
    void on_tick() {}
    void on_doorbell() { ++counters_.doorbells; }
    void run_background_once();
    std::uint64_t progress() const { return progress_; }
    bool exit_requested() const { return console_.exit_requested(); }

    const LearnerService& service() const { return service_; }
    const LearnerImageCounters& counters() const { return counters_; }
    bool peers_attached() const { return peers_.attached(); }

  private:
    // LearnerOutputs on the cell's rings and topics.
    class Links final : public LearnerOutputs {
      public:
        hal::Status send_set_point(const protocol::SetPoint& set_point) override;
        hal::Status request_offset_reset(std::uint32_t assembly) override;
        hal::Status send_assembly_record(const protocol::AssemblyRecord& record) override;
        hal::Status send_branch_point(const protocol::BranchPointRecord& point) override;
        hal::Status send_probe_record(const protocol::ProbeRecord& record) override;
        hal::Status send_heartbeat(const protocol::Heartbeat& heartbeat) override;

        RingLink to_servo;     // kSetPoints
        RingLink to_force_io;  // kForceCommands
        RingLink log;          // kAssemblyLog, read by the host
        TopicOut heartbeat;    // kLearnerHeartbeat in the servo's block
    };

    static void on_message(void* context, const hal::messaging::Message& message);
    void read_servo_status();
    void watch_peers(hal::Microseconds now);

    hal::LearnerPlatform& platform_;
    LearnerImageConfig config_;
    mitpar::learner::FixedStateTable<kLearnedStates> table_{};
    mitpar::learner::FixedStateTable<kLearnedStates> staging_{};
    std::uint8_t scratch_[table_binary_capacity(kLearnedStates)] = {};
    SharedWindowStore memory_;
    TableStore store_;
    Links links_{};
    PeerLinks<3> peers_;  // to_servo, heartbeat, to_force_io of links_
    LearnerService service_;
    LearnerConsole console_;
    hal::messaging::ReceiveEndpoint endpoint_{};
    TopicIn servo_status_{};
    TopicIn servo_heartbeat_{};
    TopicIn force_io_heartbeat_{};
    HeartbeatWatch servo_watch_{};
    HeartbeatWatch force_io_watch_{};
    bool peer_lost_ = false;
    hal::Microseconds last_attach_ = 0;
    std::uint64_t progress_ = 0;
    LearnerImageCounters counters_{};
};
static_assert(BoardImage<LearnerImage>);

}  // namespace mitpar::firmware::learner

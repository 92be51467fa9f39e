#include "firmware/learner/learner_image.hpp"

#include <utility>

#include "firmware/protocol/cell_channels.hpp"
#include "hal/messaging/shared_block.hpp"

namespace mitpar::firmware::learner {

namespace msg = hal::messaging;
using hal::BoardId;
using hal::Status;

namespace {

// The TableStore's part of the memory board: right after the shared block.
hal::SharedWindow table_window(hal::SharedWindow memory_board) {
    const std::size_t block =
        msg::block_words(protocol::kMemoryBoard, protocol::count_of(protocol::kMemoryBoard));
    return memory_board.slice(block, table_store_words(kLearnedStates));
}

}  // namespace

Status LearnerImage::Links::send_set_point(const protocol::SetPoint& set_point) {
    return to_servo.send(set_point);
}

Status LearnerImage::Links::request_offset_reset(std::uint32_t assembly) {
    return to_force_io.send(protocol::ForceCommand{protocol::ForceOp::kOffsetReset, assembly});
}

Status LearnerImage::Links::send_assembly_record(const protocol::AssemblyRecord& record) {
    return log.send(record);
}

Status LearnerImage::Links::send_branch_point(const protocol::BranchPointRecord& point) {
    return log.send(point);
}

Status LearnerImage::Links::send_probe_record(const protocol::ProbeRecord& record) {
    return log.send(record);
}

Status LearnerImage::Links::send_heartbeat(const protocol::Heartbeat& beat) {
    return heartbeat.publish(beat);
}

LearnerImage::LearnerImage(hal::LearnerPlatform& platform, const LearnerImageConfig& config)
    : platform_(platform),
      config_(config),
      memory_(table_window(platform.memory_board)),
      store_(memory_, scratch_),
      peers_(platform.peer_dpram, platform.mailbox,
             {PeerLink::ring(links_.to_servo, BoardId::kServo, protocol::kSetPoints),
              PeerLink::topic(links_.heartbeat, BoardId::kServo, protocol::kLearnerHeartbeat),
              PeerLink::ring(links_.to_force_io, BoardId::kForceIo, protocol::kForceCommands)}),
      service_(table_, memory_.word_count() > 0 ? &store_ : nullptr, links_),
      console_(platform.console, service_, staging_) {}

Status LearnerImage::start() {
    const msg::BlockResult own =
        msg::format_block(platform_.own_dpram, BoardId::kLearner, protocol::kLearnerDpram,
                          protocol::count_of(protocol::kLearnerDpram));
    if (!own.ok()) {
        return own.status;
    }
    const msg::BlockResult log =
        msg::format_block(platform_.memory_board, BoardId::kLearner, protocol::kMemoryBoard,
                          protocol::count_of(protocol::kMemoryBoard));
    if (!log.ok()) {
        return log.status;
    }
    for (const std::uint16_t id : {protocol::kForceEvents, protocol::kServoEvents}) {
        const Status status =
            receive_channel(endpoint_, platform_.own_dpram, id, &LearnerImage::on_message, this);
        if (status != Status::kOk) {
            return status;
        }
    }
    for (auto [topic, id] : {std::pair{&servo_status_, protocol::kServoStatus},
                             std::pair{&servo_heartbeat_, protocol::kServoHeartbeat},
                             std::pair{&force_io_heartbeat_, protocol::kForceIoHeartbeat}}) {
        const Status status = topic->attach(platform_.own_dpram, id);
        if (status != Status::kOk) {
            return status;
        }
    }
    // The assembly log needs no doorbell: the host polls the memory board.
    const Status status = links_.log.attach(platform_.memory_board, protocol::kAssemblyLog, nullptr,
                                            BoardId::kLearner);
    if (status != Status::kOk) {
        return status;
    }
    counters_.restore = service_.restore();
    const hal::Microseconds now = platform_.clock.now();
    last_attach_ = now;
    servo_watch_.start(now);
    force_io_watch_.start(now);
    peers_.try_attach();
    console_.begin();
    return Status::kOk;
}

void LearnerImage::run_background_once() {
    ++progress_;
    const hal::Microseconds now = platform_.clock.now();
    if (!peers_attached() && now - last_attach_ >= config_.attach_period) {
        last_attach_ = now;
        peers_.try_attach();
    }
    read_servo_status();
    endpoint_.on_tick(config_.drain_budget);
    watch_peers(now);
    service_.tick(now);
    service_.work();
    console_.poll();
}

void LearnerImage::read_servo_status() {
    if (!servo_status_.has_news()) {
        return;  // the status last read: not worth its 20 words over the VME bus again
    }
    protocol::ServoStatus status;
    msg::TopicUpdate update;
    if (servo_status_.read(status, update) == Status::kOk && update.updates > 0) {
        service_.on_servo_status(status);
    }
}

void LearnerImage::watch_peers(hal::Microseconds now) {
    struct Peer {
        TopicIn& topic;
        HeartbeatWatch& watch;
        BoardId board;
    };
    for (const Peer& peer : {Peer{servo_heartbeat_, servo_watch_, BoardId::kServo},
                             Peer{force_io_heartbeat_, force_io_watch_, BoardId::kForceIo}}) {
        // No news is the counter already seen: the watch needs no second copy of it.
        protocol::Heartbeat beat;
        msg::TopicUpdate update;
        const bool have = peer.topic.has_news() && peer.topic.read(beat, update) == Status::kOk;
        if (peer.watch.alive(have, beat.counter, now, config_.heartbeat_timeout)) {
            continue;
        }
        // Reported once per silence, and only while it matters: a series is running.
        if (!peer_lost_ && service_.running()) {
            peer_lost_ = true;
            ++counters_.peers_lost;
            protocol::Abort abort;
            abort.reason = protocol::AbortReason::kHeartbeatLost;
            abort.source = peer.board;
            abort.component = protocol::Component::kLink;
            abort.value = static_cast<float>(peer.watch.age(now)) * 1e-6F;
            abort.limit = static_cast<float>(config_.heartbeat_timeout) * 1e-6F;
            service_.on_abort(abort);
        }
        return;
    }
    peer_lost_ = false;
}

void LearnerImage::on_message(void* context, const msg::Message& message) {
    auto& self = *static_cast<LearnerImage*>(context);
    switch (static_cast<protocol::MessageType>(message.type)) {
        case protocol::MessageType::kSettled: {
            protocol::Settled settled;
            if (protocol::decode(message, settled) == Status::kOk) {
                self.service_.on_settled(settled);
                return;
            }
            break;
        }
        case protocol::MessageType::kOffsetResetDone: {
            protocol::OffsetResetDone done;
            if (protocol::decode(message, done) == Status::kOk) {
                self.service_.on_offsets_reset(done.result);
                return;
            }
            break;
        }
        case protocol::MessageType::kAbort: {
            protocol::Abort abort;
            if (protocol::decode(message, abort) == Status::kOk) {
                self.service_.on_abort(abort);
                return;
            }
            break;
        }
        case protocol::MessageType::kMoveDone:
            return;  // the pose comes with ServoStatus and Settled
        default:
            break;
    }
    ++self.counters_.bad_messages;
}

}  // namespace mitpar::firmware::learner

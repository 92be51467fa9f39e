#include "firmware/force_io/force_io_image.hpp"

#include "firmware/force_io/status_text.hpp"
#include "firmware/protocol/cell_channels.hpp"

namespace mitpar::firmware::force_io {

namespace msg = hal::messaging;
using hal::BoardId;
using hal::Status;

namespace {

protocol::Component component_of(WrenchComponent component) {
    return static_cast<protocol::Component>(static_cast<std::uint32_t>(protocol::Component::kFx) +
                                            static_cast<std::uint32_t>(component));
}

}  // namespace

ForceIoImage::ForceIoImage(hal::ForceIoPlatform& platform, const ForceIoImageConfig& config)
    : platform_(platform),
      config_(config),
      capture_(platform.jr3_port),
      peers_(platform.peer_dpram, platform.mailbox,
             {PeerLink::ring(to_learner_, BoardId::kLearner, protocol::kForceEvents),
              PeerLink::topic(heartbeat_topic_, BoardId::kLearner, protocol::kForceIoHeartbeat),
              PeerLink::ring(to_servo_, BoardId::kServo, protocol::kServoAborts)}),
      console_(platform.console, "force_io> ", &ForceIoImage::on_command, this) {}

Status ForceIoImage::start() {
    if (const Status status = service_.configure(config_.service); status != Status::kOk) {
        return status;
    }
    const msg::BlockResult formatted =
        msg::format_block(platform_.own_dpram, BoardId::kForceIo, protocol::kForceIoDpram,
                          protocol::count_of(protocol::kForceIoDpram));
    if (!formatted.ok()) {
        return formatted.status;
    }
    for (const std::uint16_t id : {protocol::kForceCommands, protocol::kMoveEvents}) {
        const Status status =
            receive_channel(endpoint_, platform_.own_dpram, id, &ForceIoImage::on_message, this);
        if (status != Status::kOk) {
            return status;
        }
    }
    const hal::Microseconds now = platform_.clock.now();
    service_.start(now);
    last_attach_ = now;
    peers_.try_attach();
    console_.begin();
    return capture_.attach();
}

void ForceIoImage::run_background_once() {
    ++progress_;
    const hal::Microseconds now = platform_.clock.now();
    if (!peers_attached() && now - last_attach_ >= config_.attach_period) {
        last_attach_ = now;
        peers_.try_attach();
    }
    handle(capture_.drain(service_, now, config_.words_per_pass));
    endpoint_.on_tick(config_.drain_budget);
    if (now - last_heartbeat_ >= config_.heartbeat_period) {
        last_heartbeat_ = now;
        const bool faulted = static_cast<bool>(service_.latched_abort());
        counters_.send_failures.count(heartbeat_topic_.publish(protocol::Heartbeat{
            BoardId::kForceIo, ++heartbeat_counter_,
            protocol::kHeartbeatRunning | (faulted ? protocol::kHeartbeatFaulted : 0u)}));
    }
    console_.poll();
}

void ForceIoImage::on_message(void* context, const msg::Message& message) {
    auto& self = *static_cast<ForceIoImage*>(context);
    switch (static_cast<protocol::MessageType>(message.type)) {
        case protocol::MessageType::kForceCommand: {
            protocol::ForceCommand command;
            if (protocol::decode(message, command) == Status::kOk) {
                ++self.counters_.offset_requests;
                self.offset_assembly_ = command.assembly;
                self.offset_pending_ = true;
                self.settle_pending_ = false;
                self.have_last_z_ = false;
                self.service_.begin_offset_reset();
                return;
            }
            break;
        }
        case protocol::MessageType::kMoveDone: {
            protocol::MoveDone done;
            if (protocol::decode(message, done) == Status::kOk) {
                self.on_move_done(done);
                return;
            }
            break;
        }
        default:
            break;
    }
    ++self.counters_.bad_messages;
}

void ForceIoImage::on_move_done(const protocol::MoveDone& done) {
    ++counters_.moves;
    const float dz = have_last_z_ ? done.commanded_z_in - last_z_ : 0.0F;
    last_z_ = done.commanded_z_in;
    have_last_z_ = true;
    move_ = done;
    settle_pending_ = true;
    offset_pending_ = false;
    service_.begin_settle(dz);
}

void ForceIoImage::handle(const StepResult& result) {
    if (result.abort) {
        ++counters_.aborts;
        send_abort(result.abort);
    }
    switch (result.event) {
        case ForceEvent::kNone:
            break;
        case ForceEvent::kOffsetsReset:
        case ForceEvent::kOffsetResetFailed:
            if (offset_pending_) {
                offset_pending_ = false;
                ++counters_.offset_replies;
                const protocol::OffsetResetDone done{offset_assembly_,
                                                     result.event == ForceEvent::kOffsetsReset
                                                         ? protocol::OffsetResult::kOk
                                                         : protocol::OffsetResult::kFailed};
                counters_.send_failures.count(to_learner_.send(done));
            }
            break;
        case ForceEvent::kSettleTimeout:
            ++counters_.settle_timeouts;
            [[fallthrough]];
        case ForceEvent::kSettled:
            if (settle_pending_) {
                settle_pending_ = false;
                ++counters_.settled;
                const SettledForces& s = result.settled;
                protocol::Settled out;
                out.move_id = move_.move_id;
                out.mean = {s.task.fx,     s.wrench[index(WrenchComponent::kFy)],
                            s.task.fz,     s.wrench[index(WrenchComponent::kMx)],
                            s.task.ftheta, s.wrench[index(WrenchComponent::kMz)]};
                if (s.derivatives.valid) {
                    out.d_dz.fx = s.derivatives.dfx_dz;
                    out.d_dz.fz = s.derivatives.dfz_dz;
                    out.d_dz.my = s.derivatives.dftheta_dz;
                }
                out.z_in = move_.grip_z_in;
                out.samples = s.samples;
                out.grip_x_in = move_.grip_x_in;
                out.grip_z_in = move_.grip_z_in;
                out.grip_theta_rad = move_.grip_theta_rad;
                counters_.send_failures.count(to_learner_.send(out));
            }
            break;
    }
}

void ForceIoImage::send_abort(const AbortEvent& event) {
    protocol::Abort abort;
    abort.source = BoardId::kForceIo;
    abort.move_id = move_.move_id;
    abort.value = event.value;
    switch (event.reason) {
        case AbortReason::kOverload:
            abort.reason = protocol::AbortReason::kForceOverload;
            abort.component = component_of(event.component);
            abort.limit = config_.service.overload.limits[index(event.component)];
            break;
        case AbortReason::kSaturation:
            // A channel at the converter's end reads at least full scale: an overload whose
            // size is unknown, not a broken sensor (a disconnect is that).
            abort.reason = protocol::AbortReason::kForceOverload;
            abort.component = component_of(event.component);
            abort.limit = config_.service.overload.saturation_counts;
            break;
        case AbortReason::kDisconnected:
        case AbortReason::kNone:
            abort.reason = protocol::AbortReason::kSensorFault;
            abort.component = protocol::Component::kLink;
            break;
    }
    // The servo trips on any Abort from this board (its one abort channel).
    counters_.send_failures.count(to_servo_.send(abort));
    counters_.send_failures.count(to_learner_.send(abort));
}

void ForceIoImage::on_command(void* context, const char* line, std::size_t length) {
    auto& self = *static_cast<ForceIoImage*>(context);
    if (CommandConsole::is(line, length, "status")) {
        std::size_t written = 0;
        format_status(self.service_.status(), self.text_, written);
        self.console_.write(self.text_, written);
    } else if (CommandConsole::is(line, length, "ack")) {
        self.service_.acknowledge_abort();
        self.console_.write("abort acknowledged\n");
    } else if (CommandConsole::is(line, length, "exit")) {
        self.exit_requested_ = true;
        self.console_.write("back to the monitor\n");
    } else if (CommandConsole::is(line, length, "help")) {
        self.console_.write(
            "status  forces, offsets, abort, stream health\n"
            "ack     acknowledge a latched abort\n"
            "exit    leave the image for the ROM monitor\n"
            "help    this list\n");
    } else {
        self.console_.write("error: unknown command (help lists them)\n");
    }
}

}  // namespace mitpar::firmware::force_io

#include "firmware/servo/servo_image.hpp"

#include <array>
#include <cinttypes>

#include "firmware/common/integer_printf.hpp"
#include "firmware/protocol/cell_channels.hpp"
#include "firmware/servo/status_format.hpp"
#include "hal/interrupts.hpp"

namespace mitpar::firmware::servo {

namespace msg = hal::messaging;
using hal::BoardId;
using hal::Status;

namespace {

constexpr unsigned kX = hal::index_of(Axis::kX);
constexpr unsigned kZ = hal::index_of(Axis::kZ);
constexpr unsigned kTilt = hal::index_of(Axis::kTilt);

// A period in ticks for a countdown: at least 1.
std::uint32_t every(std::uint32_t ticks) {
    return ticks > 0 ? ticks : 1;
}

std::uint32_t fault_bits(TripCause cause) {
    switch (cause) {
        case TripCause::kNone:
            return 0;
        case TripCause::kHeartbeatLost:
            return protocol::kFaultWatchdog;
        case TripCause::kForceOverload:
            return protocol::kFaultOverload;
        case TripCause::kFollowingError:
            return protocol::kFaultFollowingError;
        case TripCause::kFrozenEncoder:
            return protocol::kFaultEncoder;
        case TripCause::kHalError:
            return protocol::kFaultAmplifier;
    }
    return 0;
}

protocol::Component axis_component(std::uint8_t axis) {
    return axis < kAxisCount ? static_cast<protocol::Component>(
                                   static_cast<std::uint32_t>(protocol::Component::kAxisX) + axis)
                             : protocol::Component::kNone;
}

}  // namespace

namespace {

// The controller's view of the platform's wiring.
HalAxisDrives axis_drives(const hal::ServoPlatform& platform) {
    HalAxisDrives drives{};
    for (unsigned i = 0; i < kAxisCount; ++i) {
        const hal::AxisIo& axis = platform.axes[i];
        drives[i] = {axis.encoder, axis.encoder_channel, axis.dac, axis.dac_channel,
                     axis.amplifier_enable};
    }
    return drives;
}

}  // namespace

ServoImage::ServoImage(hal::ServoPlatform& platform, const ServoImageConfig& config)
    : platform_(platform),
      config_(config),
      controller_(config_.servo, HalServoDevices{platform.amplifier_io, axis_drives(platform)}),
      peers_(platform.peer_dpram, platform.mailbox,
             {PeerLink::ring(to_learner_, BoardId::kLearner, protocol::kServoEvents),
              PeerLink::topic(status_topic_, BoardId::kLearner, protocol::kServoStatus),
              PeerLink::topic(heartbeat_topic_, BoardId::kLearner, protocol::kServoHeartbeat),
              PeerLink::ring(to_force_io_, BoardId::kForceIo, protocol::kMoveEvents)}),
      console_(platform.console, "servo> ", &ServoImage::on_command, this) {
    move_done_.configure(config_.move_done, config_.servo);
}

Status ServoImage::start() {
    if (const Status status = controller_.init(); status != Status::kOk) {
        return status;
    }
    const msg::BlockResult formatted =
        msg::format_block(platform_.own_dpram, BoardId::kServo, protocol::kServoDpram,
                          protocol::count_of(protocol::kServoDpram));
    if (!formatted.ok()) {
        return formatted.status;
    }
    for (const std::uint16_t id : {protocol::kSetPoints, protocol::kServoAborts}) {
        const Status status =
            receive_channel(endpoint_, platform_.own_dpram, id, &ServoImage::on_message, this);
        if (status != Status::kOk) {
            return status;
        }
    }
    if (const Status status =
            learner_heartbeat_.attach(platform_.own_dpram, protocol::kLearnerHeartbeat);
        status != Status::kOk) {
        return status;
    }
    peers_.try_attach();  // the peers may not be formatted yet: retried from the tick
    all_attached_ = peers_.attached();
    attach_countdown_ = every(config_.attach_every);
    publish_countdown_ = every(config_.publish_every);
    console_.begin();
    return Status::kOk;
}

void ServoImage::on_tick() {
    const hal::Microseconds now = platform_.clock.now();
    ++ticks_;
    ++progress_;
    if (!all_attached_ && --attach_countdown_ == 0) {
        // One link a tick while they attach; after a link that is not ready, a pause.
        attach_countdown_ = peers_.try_attach_next() ? 1 : every(config_.attach_every);
        all_attached_ = peers_.attached();
    }
    if (reset_requested_) {
        reset_requested_ = false;
        controller_.reset_trip();
        ++trip_resets_;
        trip_reported_ = false;
        extra_faults_ = 0;
    }
    endpoint_.on_tick(config_.drain_budget);
    read_heartbeat(now);
    if (controller_.state() == ServoState::kDisabled && heartbeat_fresh_) {
        counters_.send_failures.count(controller_.enable(now));
    }
    controller_.tick(now);

    // Engineering units only for what leaves the board: a move's end, a trip, a publish.
    // The checks are here, not in the callees, so an idle tick calls neither.
    const ServoState state = controller_.state();
    if (following_move(state)) {
        track_move();
    }
    if (trip_to_report(state)) {
        report_trip();
    }
    if (--publish_countdown_ == 0) {
        publish_countdown_ = every(config_.publish_every);
        if (published_at_ != ticks_) {
            publish();
        }
    }
}

void ServoImage::read_heartbeat(hal::Microseconds now) {
    heartbeat_fresh_ = false;
    if (!learner_heartbeat_.has_news()) {
        return;  // a beat already heard is not fresh again
    }
    protocol::Heartbeat heartbeat;
    msg::TopicUpdate update;
    if (learner_heartbeat_.read(heartbeat, update) != Status::kOk || update.updates == 0 ||
        heartbeat.board != BoardId::kLearner) {
        return;
    }
    heartbeat_fresh_ = true;
    ++counters_.heartbeats_heard;
    controller_.note_heartbeat(heartbeat.counter, now);
}

void ServoImage::on_message(void* context, const msg::Message& message) {
    auto& self = *static_cast<ServoImage*>(context);
    switch (static_cast<protocol::MessageType>(message.type)) {
        case protocol::MessageType::kSetPoint: {
            protocol::SetPoint set_point;
            if (protocol::decode(message, set_point) == Status::kOk) {
                self.apply(set_point);
                return;
            }
            ++self.counters_.set_points_rejected;
            break;
        }
        case protocol::MessageType::kAbort: {
            protocol::Abort abort;
            if (protocol::decode(message, abort) == Status::kOk) {
                ++self.counters_.overloads;
                self.controller_.note_overload();
                return;
            }
            break;
        }
        default:
            break;
    }
    ++self.counters_.bad_messages;
}

// Tells the learner at once that a move will never be done, and why: the first axis whose
// target is outside its travel (or none: the servo was not running).
void ServoImage::refuse(std::uint32_t move_id, const AxisPositions& target) {
    protocol::Abort abort;
    abort.reason = protocol::AbortReason::kMoveRejected;
    abort.source = BoardId::kServo;
    abort.move_id = move_id;
    const unsigned i = first_axis_outside_travel(config_.servo, target);
    if (i < kAxisCount) {
        const AxisLimits& l = config_.servo.axes[i].limits;
        abort.component = static_cast<protocol::Component>(
            static_cast<std::uint32_t>(protocol::Component::kAxisX) + i);
        abort.value = target[i];
        abort.limit = target[i] < l.travel_min ? l.travel_min : l.travel_max;
    }
    counters_.send_failures.count(to_learner_.send(abort));
}

void ServoImage::apply(const protocol::SetPoint& set_point) {
    AxisPositions target = controller_.targets();
    if (set_point.frame == protocol::SetPointFrame::kGrip) {
        target[kX] = set_point.grip_x_in;
        target[kZ] = set_point.grip_z_in;
        target[kTilt] = set_point.grip_theta_rad;
    } else {
        for (unsigned i = 0; i < kAxisCount; ++i) {
            target[i] = set_point.axis[i];
        }
    }
    if (controller_.set_target(target, set_point.move_id) != Status::kOk) {
        ++counters_.set_points_rejected;
        extra_faults_ |= protocol::kFaultSetPointRejected;
        refuse(set_point.move_id, target);
        return;
    }
    ++counters_.set_points;
    extra_faults_ &= ~protocol::kFaultSetPointRejected;
    move_pending_ = true;
    move_id_ = set_point.move_id;
    commanded_z_ = target[kZ];
    move_done_.restart();
}

void ServoImage::track_move() {
    std::array<AxisMotion, kPoseAxisCount> pose;
    for (unsigned i = 0; i < kPoseAxisCount; ++i) {
        pose[i] = controller_.motion(kPoseAxes[i]);
    }
    const MoveVerdict verdict = move_done_.update(pose);
    if (!verdict.done) {
        return;
    }
    move_pending_ = false;
    ++counters_.moves_done;
    counters_.moves_timed_out += verdict.timed_out ? 1 : 0;
    const protocol::MoveDone done{move_id_,
                                  commanded_z_,
                                  controller_.position(kX),
                                  controller_.position(kZ),
                                  controller_.position(kTilt),
                                  controller_.tick_count(),
                                  (verdict.in_position ? protocol::kMoveInPosition : 0u) |
                                      (verdict.timed_out ? protocol::kMoveTimedOut : 0u)};
    // The learner takes the measured pose from the ServoStatus of this move id: publish
    // it before the Settled that the move-done starts can reach the learner.
    publish();
    counters_.send_failures.count(to_force_io_.send(done));
    counters_.send_failures.count(to_learner_.send(done));
}

void ServoImage::report_trip() {
    protocol::Abort abort;
    abort.source = BoardId::kServo;
    abort.move_id = controller_.move_id();
    const Trip& trip = controller_.trip();
    switch (trip.cause) {
        case TripCause::kHeartbeatLost:
            abort.reason = protocol::AbortReason::kHeartbeatLost;
            abort.component = protocol::Component::kLink;
            abort.value = static_cast<float>(controller_.heartbeat_age()) * 1e-6f;
            abort.limit = static_cast<float>(config_.servo.heartbeat_timeout_us) * 1e-6f;
            break;
        case TripCause::kForceOverload:
            abort.reason = protocol::AbortReason::kForceOverload;
            break;
        default:
            abort.reason = protocol::AbortReason::kServoFault;
            abort.component = axis_component(trip.axis);
            if (trip.axis < kAxisCount) {
                abort.value = controller_.following_error(trip.axis);
                abort.limit = config_.servo.axes[trip.axis].limits.following_error;
            }
            break;
    }
    // Until the learner's ring is attached and takes it, try again on the next tick.
    if (to_learner_.send(abort) == Status::kOk) {
        trip_reported_ = true;
        ++counters_.aborts_sent;
        publish();
    }
}

void ServoImage::publish() {
    published_at_ = ticks_;
    protocol::ServoStatus out;
    out.tick = controller_.tick_count();
    out.move_id = controller_.move_id();
    controller_.positions_and_errors(out.position, out.following_error);
    const ServoState state = controller_.state();
    const Trip& trip = controller_.trip();
    out.amplifiers_enabled =
        controller_.amplifiers() == AmplifierState::kOn ? (1u << kAxisCount) - 1 : 0;
    out.faults = fault_bits(trip.cause) | extra_faults_;
    out.trip_resets = trip_resets_;
    counters_.send_failures.count(status_topic_.publish(out));

    std::uint32_t flags = state == ServoState::kRunning ? protocol::kHeartbeatRunning : 0;
    flags |= state == ServoState::kTripped ? protocol::kHeartbeatFaulted : 0;
    counters_.send_failures.count(heartbeat_topic_.publish(
        protocol::Heartbeat{BoardId::kServo, ++heartbeat_counter_, flags}));
}

void ServoImage::run_background_once() {
    ++progress_;
    console_.poll();
}

void ServoImage::on_command(void* context, const char* line, std::size_t length) {
    auto& self = *static_cast<ServoImage*>(context);
    if (CommandConsole::is(line, length, "status")) {
        self.print_status();
    } else if (CommandConsole::is(line, length, "reset")) {
        hal::CriticalSection masked(self.platform_.interrupts);
        self.reset_requested_ = true;
        self.console_.write(
            "trip cleared at the next tick; amplifiers on with the next "
            "learner heartbeat\n");
    } else if (CommandConsole::is(line, length, "exit")) {
        self.exit_requested_ = true;
        self.console_.write("amplifiers off; back to the monitor\n");
    } else if (CommandConsole::is(line, length, "help")) {
        self.console_.write(
            "status  the servo's state, axes and trip\n"
            "reset   clear a latched trip\n"
            "exit    amplifiers off, leave the image for the ROM monitor\n"
            "help    this list\n");
    } else {
        self.console_.write("error: unknown command (help lists them)\n");
    }
}

void ServoImage::print_status() {
    ServoStatus snapshot;
    {
        hal::CriticalSection masked(platform_.interrupts);
        snapshot = controller_.status();
    }
    const FormatResult text = format_status(snapshot, text_, sizeof text_);
    console_.write(text_, text.length);
    const int n = format_text(text_, sizeof text_,
                              "moves: %" PRIu32 " done, %" PRIu32
                              " timed out still moving; set points %" PRIu32 " accepted, %" PRIu32
                              " rejected\n",
                              counters_.moves_done, counters_.moves_timed_out, counters_.set_points,
                              counters_.set_points_rejected);
    if (n > 0) {
        console_.write(text_, static_cast<std::size_t>(n) < sizeof text_
                                  ? static_cast<std::size_t>(n)
                                  : sizeof text_ - 1);
    }
}

}  // namespace mitpar::firmware::servo

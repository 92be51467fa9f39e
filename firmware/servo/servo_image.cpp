#include "firmware/servo/servo_image.hpp"

#include <cinttypes>
#include <cstdio>

#include <math.h>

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
constexpr unsigned kPoseAxes[] = {kX, kZ, kTilt};  // the grip pose's axes, still_ order

bool near(float value, float tolerance) {
    return fabsf(value) <= tolerance;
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

Status WiredEncoders::read(unsigned channel, std::int32_t& counts) {
    if (channel >= kAxisCount) {
        return Status::kInvalidArgument;
    }
    const hal::AxisIo& axis = platform_.axes[channel];
    return axis.encoder->read(axis.encoder_channel, counts);
}

Status WiredEncoders::preset(unsigned channel, std::int32_t counts) {
    if (channel >= kAxisCount) {
        return Status::kInvalidArgument;
    }
    const hal::AxisIo& axis = platform_.axes[channel];
    return axis.encoder->preset(axis.encoder_channel, counts);
}

namespace {

// The controller's view of the platform's wiring: encoder channel i of WiredEncoders is
// axis i.
AxisDrives<hal::AnalogOutput> axis_drives(const hal::ServoPlatform& platform) {
    AxisDrives<hal::AnalogOutput> drives{};
    for (unsigned i = 0; i < kAxisCount; ++i) {
        const hal::AxisIo& axis = platform.axes[i];
        drives[i] = {axis.dac, axis.dac_channel, i, axis.amplifier_enable};
    }
    return drives;
}

}  // namespace

ServoImage::ServoImage(hal::ServoPlatform& platform, const ServoImageConfig& config)
    : platform_(platform),
      config_(config),
      encoders_(platform),
      controller_(config_.servo,
                  HalServoDevices{encoders_, platform.amplifier_io, axis_drives(platform)}),
      peers_(platform.peer_dpram, platform.mailbox,
             {PeerLink::ring(to_learner_, BoardId::kLearner, protocol::kServoEvents),
              PeerLink::topic(status_topic_, BoardId::kLearner, protocol::kServoStatus),
              PeerLink::topic(heartbeat_topic_, BoardId::kLearner, protocol::kServoHeartbeat),
              PeerLink::ring(to_force_io_, BoardId::kForceIo, protocol::kMoveEvents)}),
      console_(platform.console, "servo> ", &ServoImage::on_command, this) {
    for (unsigned i = 0; i < 3; ++i) {
        still_[i].configure(config_.move_done.still_band_counts /
                            config_.servo.axes[kPoseAxes[i]].counts_per_unit);
    }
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
    console_.begin();
    return Status::kOk;
}

void ServoImage::on_tick() {
    const hal::Microseconds now = platform_.clock.now();
    ++ticks_;
    ++progress_;
    if (!peers_attached() && ticks_ % config_.attach_every == 0) {
        peers_.try_attach();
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

    // The status is six axes in engineering units: built only on a tick that reads it (a
    // move to follow, a trip to report, a publish), not on the settle's idle ticks.
    const ServoState state = controller_.state();
    const bool publishing = ticks_ % config_.publish_every == 0;
    if (!following_move(state) && !trip_to_report(state) && !publishing) {
        return;
    }
    const ServoStatus status = controller_.status();
    track_move(status);
    report_trip(status);
    if (publishing) {
        publish(status);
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
    const ServoStatus now = controller_.status();
    AxisPositions target{};
    for (unsigned i = 0; i < kAxisCount; ++i) {
        target[i] = now.axes[i].target;
    }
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
    arrived_ticks_ = 0;
    at_target_ticks_ = 0;
    for (StillDetector& still : still_) {
        still.restart(0.0f);
    }
}

void ServoImage::track_move(const ServoStatus& status) {
    if (!following_move(status.state)) {
        return;
    }
    const MoveDoneConfig& limits = config_.move_done;
    bool arrived = true;
    bool at_targets = true;
    std::uint32_t still_ticks = limits.stalled_ticks;
    for (unsigned i = 0; i < 3; ++i) {
        const AxisStatus& a = status.axes[kPoseAxes[i]];
        const bool rotary = kPoseAxes[i] == kTilt;
        const bool at_target = a.set_point == a.target;
        at_targets = at_targets && at_target;
        arrived = arrived && at_target &&
                  near(a.velocity, rotary ? limits.rest_rad_per_s : limits.rest_in_per_s) &&
                  near(a.target - a.position, rotary ? limits.position_rad : limits.position_in);
        if (at_target) {
            const std::uint32_t t = still_[i].update(a.position);
            still_ticks = t < still_ticks ? t : still_ticks;
        } else {
            still_[i].restart(a.position);
            still_ticks = 0;
        }
    }
    arrived_ticks_ = arrived ? arrived_ticks_ + 1 : 0;
    at_target_ticks_ = at_targets ? at_target_ticks_ + 1 : 0;
    const bool in_position = arrived_ticks_ >= limits.ticks;
    const bool timed_out = at_target_ticks_ >= limits.timeout_ticks;
    if (!in_position && still_ticks < limits.stalled_ticks && !timed_out) {
        return;
    }
    move_pending_ = false;
    ++counters_.moves_done;
    const bool only_timed_out = timed_out && !in_position && still_ticks < limits.stalled_ticks;
    counters_.moves_timed_out += only_timed_out ? 1 : 0;
    const protocol::MoveDone done{move_id_,
                                  commanded_z_,
                                  status.axes[kX].position,
                                  status.axes[kZ].position,
                                  status.axes[kTilt].position,
                                  status.tick,
                                  (in_position ? protocol::kMoveInPosition : 0u) |
                                      (only_timed_out ? protocol::kMoveTimedOut : 0u)};
    // The learner takes the measured pose from the ServoStatus of this move id: publish
    // it before the Settled that the move-done starts can reach the learner.
    publish(status);
    counters_.send_failures.count(to_force_io_.send(done));
    counters_.send_failures.count(to_learner_.send(done));
}

void ServoImage::report_trip(const ServoStatus& status) {
    if (!trip_to_report(status.state)) {
        return;
    }
    protocol::Abort abort;
    abort.source = BoardId::kServo;
    abort.move_id = status.move_id;
    const Trip& trip = status.trip;
    switch (trip.cause) {
        case TripCause::kHeartbeatLost:
            abort.reason = protocol::AbortReason::kHeartbeatLost;
            abort.component = protocol::Component::kLink;
            abort.value = static_cast<float>(status.heartbeat_age_us) * 1e-6f;
            abort.limit = static_cast<float>(config_.servo.heartbeat_timeout_us) * 1e-6f;
            break;
        case TripCause::kForceOverload:
            abort.reason = protocol::AbortReason::kForceOverload;
            break;
        default:
            abort.reason = protocol::AbortReason::kServoFault;
            abort.component = axis_component(trip.axis);
            if (trip.axis < kAxisCount) {
                abort.value = status.axes[trip.axis].following_error;
                abort.limit = config_.servo.axes[trip.axis].limits.following_error;
            }
            break;
    }
    // Until the learner's ring is attached and takes it, try again on the next tick.
    if (to_learner_.send(abort) == Status::kOk) {
        trip_reported_ = true;
        ++counters_.aborts_sent;
        publish(status);
    }
}

void ServoImage::publish(const ServoStatus& status) {
    protocol::ServoStatus out;
    out.tick = status.tick;
    out.move_id = status.move_id;
    for (unsigned i = 0; i < kAxisCount; ++i) {
        out.position[i] = status.axes[i].position;
        out.following_error[i] = status.axes[i].following_error;
    }
    out.amplifiers_enabled = status.amplifiers == AmplifierState::kOn ? (1u << kAxisCount) - 1 : 0;
    out.faults = fault_bits(status.trip.cause) | extra_faults_;
    out.trip_resets = trip_resets_;
    counters_.send_failures.count(status_topic_.publish(out));

    std::uint32_t flags = status.state == ServoState::kRunning ? protocol::kHeartbeatRunning : 0;
    flags |= status.state == ServoState::kTripped ? protocol::kHeartbeatFaulted : 0;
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
    const int n = std::snprintf(text_, sizeof text_,
                                "moves: %" PRIu32 " done, %" PRIu32
                                " timed out still moving; set points %" PRIu32 " accepted, %" PRIu32
                                " rejected\n",
                                counters_.moves_done, counters_.moves_timed_out,
                                counters_.set_points, counters_.set_points_rejected);
    if (n > 0) {
        console_.write(text_, static_cast<std::size_t>(n) < sizeof text_
                                  ? static_cast<std::size_t>(n)
                                  : sizeof text_ - 1);
    }
}

}  // namespace mitpar::firmware::servo

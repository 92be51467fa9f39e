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
      controller_(config_.servo, HalServoDevices{platform.amplifier_io, axis_drives(platform)},
                  platform.axis_io),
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
    {
        hal::SharedWindow ring;
        Status status = find_channel(platform_.own_dpram, protocol::kServoAborts,
                                     msg::ChannelKind::kRing, ring);
        if (status == Status::kOk) {
            status = aborts_.attach(ring);
        }
        if (status != Status::kOk) {
            return status;
        }
    }
    if (const Status status =
            receive_channel(set_points_, platform_.own_dpram, protocol::kSetPoints,
                            &ServoImage::on_set_point, this);
        status != Status::kOk) {
        return status;
    }
    if (const Status status =
            learner_heartbeat_.attach(platform_.own_dpram, protocol::kLearnerHeartbeat);
        status != Status::kOk) {
        return status;
    }
    peers_.try_attach();  // the peers may not be formatted yet: retried by the background
    all_attached_ = peers_.attached();
    publish_countdown_ = every(config_.publish_every);
    console_.begin();
    return Status::kOk;
}

void ServoImage::on_tick() {
    // The servo's clock counts this tick's expiries (board/mvme340/tick_clock.hpp; the
    // host's runs with the tick's own period): read once, then counted on, it is the same
    // time without a masked read of the clock's driver on every tick.
    if (tick_time_ == 0) {
        tick_time_ = platform_.clock.now();
    } else {
        tick_time_ += config_.servo.tick_period_us;
    }
    const hal::Microseconds now = tick_time_;
    ++progress_;
    if (reset_requested_) {
        reset_requested_ = false;
        controller_.reset_trip();
        ++trip_resets_;
    }
    // force_io rings the mailbox after each abort it sends: a tick drains the ring when a
    // doorbell came since its last drain; the background drains it too (tick masked), so an
    // abort whose doorbell was lost waits a background pass, not for ever.
    if (counters_.doorbells != doorbells_drained_) {
        doorbells_drained_ = counters_.doorbells;
        drain_aborts();
    }
    controller_.tick(now);
    // After a fresh heartbeat the amplifiers come on holding the readings this tick took;
    // the axes are servoed from the next tick.
    const bool heartbeat_fresh = counters_.heartbeats_heard != heartbeats_used_;
    heartbeats_used_ = counters_.heartbeats_heard;
    if (heartbeat_fresh && controller_.state() == ServoState::kDisabled &&
        controller_.enable_at_last_reading(now) != Status::kOk) {
        ++counters_.enable_failures;
    }

    const ServoState state = controller_.state();
    if (move_pending_ && state == ServoState::kRunning) {
        sample_pose();
    }
    if (state == ServoState::kTripped && last_state_ != ServoState::kTripped) {
        ++trips_;
    }
    last_state_ = state;
    if (--publish_countdown_ == 0) {
        publish_countdown_ = every(config_.publish_every);
        publish_due_ = true;
    }
}

void ServoImage::drain_aborts() {
    aborts_.drain(
        [this](const msg::Message& message) {
            protocol::Abort abort;
            if (static_cast<protocol::MessageType>(message.type) == protocol::MessageType::kAbort &&
                protocol::decode(message, abort) == Status::kOk) {
                ++counters_.overloads;
                controller_.note_overload();
                return;
            }
            ++counters_.bad_messages;
        },
        config_.drain_budget);
}

void ServoImage::snapshot(TickSnapshot& out) const {
    out.tick = controller_.tick_count();
    out.move_id = controller_.move_id();
    out.state = controller_.state();
    out.amplifiers = controller_.amplifiers();
    out.trip_cause = controller_.trip().cause;
    out.trip_resets = trip_resets_;
    controller_.readings(out.readings);
}

void ServoImage::sample_pose() {
    if (poses_head_ - poses_tail_ >= kMaxPoseSamples) {
        ++counters_.poses_lost;
        return;
    }
    PoseSample& sample = pose_samples_[poses_head_ % kMaxPoseSamples];
    sample.tick = controller_.tick_count();
    sample.at_target =
        controller_.motions(kPoseAxes, sample.counts, sample.velocity_q16, sample.error_q8);
    ++poses_head_;
}

bool ServoImage::exit_requested() const {
    return exit_requested_;
}

void ServoImage::run_background_once() {
    ++progress_;
    run_bottom_half();
    console_.poll();
}

void ServoImage::read_heartbeat() {
    if (!learner_heartbeat_.has_news()) {
        return;  // a beat already heard is not fresh again
    }
    protocol::Heartbeat heartbeat;
    msg::TopicUpdate update;
    if (learner_heartbeat_.read(heartbeat, update) != Status::kOk || update.updates == 0 ||
        heartbeat.board != BoardId::kLearner) {
        return;
    }
    hal::CriticalSection masked(platform_.interrupts);
    controller_.note_heartbeat(heartbeat.counter, platform_.clock.now());
    ++counters_.heartbeats_heard;
}

void ServoImage::run_bottom_half() {
    {
        hal::CriticalSection masked(platform_.interrupts);
        drain_aborts();
    }
    read_heartbeat();
    if (!all_attached_) {
        peers_.try_attach();
        all_attached_ = peers_.attached();
    }
    track_move();
    report_trip();
    bool due = false;
    TickSnapshot now;
    {
        hal::CriticalSection masked(platform_.interrupts);
        if (publish_due_) {
            publish_due_ = false;
            due = true;
            snapshot(now);
        }
    }
    if (due) {
        publish(now);
    }
    set_points_.on_tick(config_.drain_budget);
}

void ServoImage::track_move() {
    for (;;) {
        PoseSample sample;
        bool lost = false;
        {
            hal::CriticalSection masked(platform_.interrupts);
            if (!move_pending_ || poses_tail_ == poses_head_) {
                return;
            }
            sample = pose_samples_[poses_tail_ % kMaxPoseSamples];
            ++poses_tail_;
            lost = counters_.poses_lost != poses_lost_seen_;
            poses_lost_seen_ = counters_.poses_lost;
        }
        if (lost) {
            move_done_.restart();  // the ticks counted no longer follow each other
        }
        std::array<AxisMotion, kPoseAxisCount> pose;
        for (unsigned i = 0; i < kPoseAxisCount; ++i) {
            pose[i] = {sample.counts[i], sample.velocity_q16[i], sample.error_q8[i],
                       (sample.at_target & (1u << i)) != 0};
        }
        const MoveVerdict verdict = move_done_.update(pose);
        if (verdict.done) {
            send_move_done(sample, verdict);
            return;
        }
    }
}

void ServoImage::send_move_done(const PoseSample& at, const MoveVerdict& verdict) {
    TickSnapshot now;
    {
        hal::CriticalSection masked(platform_.interrupts);
        move_pending_ = false;
        poses_tail_ = poses_head_;  // the rest were this move's
        snapshot(now);
    }
    ++counters_.moves_done;
    counters_.moves_timed_out += verdict.timed_out ? 1 : 0;
    const protocol::MoveDone done{move_id_,
                                  commanded_z_,
                                  controller_.position_at(kX, at.counts[0]),
                                  controller_.position_at(kZ, at.counts[1]),
                                  controller_.position_at(kTilt, at.counts[2]),
                                  at.tick,
                                  (verdict.in_position ? protocol::kMoveInPosition : 0u) |
                                      (verdict.timed_out ? protocol::kMoveTimedOut : 0u)};
    // The learner takes the measured pose from the ServoStatus of this move id: publish
    // it before the Settled that the move-done starts can reach the learner.
    publish(now);
    counters_.send_failures.count(to_force_io_.send(done));
    counters_.send_failures.count(to_learner_.send(done));
}

void ServoImage::report_trip() {
    protocol::Abort abort;
    std::uint32_t trips = 0;
    TickSnapshot at;
    {
        hal::CriticalSection masked(platform_.interrupts);
        if (trips_ == trips_reported_) {
            return;
        }
        trips = trips_;
        if (controller_.state() != ServoState::kTripped) {
            trips_reported_ = trips;  // reset before it was reported: nothing to tell
            return;
        }
        snapshot(at);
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
    }
    // Until the learner's ring is attached and takes it, tried again on the next pass.
    if (to_learner_.send(abort) == Status::kOk) {
        trips_reported_ = trips;
        ++counters_.aborts_sent;
        publish(at);
    }
}

void ServoImage::publish(const TickSnapshot& at) {
    protocol::ServoStatus out;
    out.tick = at.tick;
    out.move_id = at.move_id;
    controller_.to_units(at.readings, out.position, out.following_error);
    out.amplifiers_enabled = at.amplifiers == AmplifierState::kOn ? (1u << kAxisCount) - 1 : 0;
    out.faults = fault_bits(at.trip_cause) | extra_faults_;
    out.trip_resets = at.trip_resets;
    counters_.send_failures.count(status_topic_.publish(out));

    std::uint32_t flags = at.state == ServoState::kRunning ? protocol::kHeartbeatRunning : 0;
    flags |= at.state == ServoState::kTripped ? protocol::kHeartbeatFaulted : 0;
    counters_.send_failures.count(heartbeat_topic_.publish(
        protocol::Heartbeat{BoardId::kServo, ++heartbeat_counter_, flags}));
}

void ServoImage::on_set_point(void* context, const msg::Message& message) {
    auto& self = *static_cast<ServoImage*>(context);
    protocol::SetPoint set_point;
    if (static_cast<protocol::MessageType>(message.type) == protocol::MessageType::kSetPoint &&
        protocol::decode(message, set_point) == Status::kOk) {
        self.apply(set_point);
        return;
    }
    ++self.counters_.set_points_rejected;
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
    AxisPositions target{};
    Status accepted = Status::kNotReady;
    {
        hal::CriticalSection masked(platform_.interrupts);
        target = controller_.targets();
        if (set_point.frame == protocol::SetPointFrame::kGrip) {
            target[kX] = set_point.grip_x_in;
            target[kZ] = set_point.grip_z_in;
            target[kTilt] = set_point.grip_theta_rad;
        } else {
            for (unsigned i = 0; i < kAxisCount; ++i) {
                target[i] = set_point.axis[i];
            }
        }
        accepted = controller_.set_target(target, set_point.move_id);
        if (accepted == Status::kOk) {
            move_pending_ = true;
            poses_tail_ = poses_head_;  // the last move's, if any
        }
    }
    if (accepted != Status::kOk) {
        ++counters_.set_points_rejected;
        extra_faults_ |= protocol::kFaultSetPointRejected;
        refuse(set_point.move_id, target);
        return;
    }
    ++counters_.set_points;
    extra_faults_ &= ~protocol::kFaultSetPointRejected;
    move_id_ = set_point.move_id;
    commanded_z_ = target[kZ];
    move_done_.restart();
}

void ServoImage::on_command(void* context, const char* line, std::size_t length) {
    auto& self = *static_cast<ServoImage*>(context);
    if (CommandConsole::is(line, length, "status")) {
        self.print_status();
    } else if (CommandConsole::is(line, length, "reset")) {
        hal::CriticalSection masked(self.platform_.interrupts);
        self.reset_requested_ = true;
        self.extra_faults_ = 0;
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

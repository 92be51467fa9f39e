// The servo image: the six-axis controller on the servo board's devices, fed by the
// learner's set points and heartbeat and force_io's overload aborts, reporting moves
// that reached their set point, its status and its trips (firmware/protocol/cell_channels.hpp).
//
// Contexts (host_sim/engine/image_runner.hpp):
//   on_tick()            timer interrupt, 1 kHz: what must be periodic and what safety
//                        needs. It drains the abort ring (force_io's overloads) when the
//                        mailbox rang (the background drains it too), turns the
//                        amplifiers on after a fresh learner heartbeat, runs the control
//                        tick (its watchdog trips when the heartbeat noted is too old; a trip
//                        turns the amplifiers off on the same tick). What leaves the board
//                        it only notes for the bottom half: while a move is followed, each
//                        tick's pose (pose_samples_), a trip (trips_), a status due
//                        (publish_due_). It uses no floating point, so its ISR entry does
//                        not save the 68881 (servo_controller.hpp).
//   on_doorbell()        mailbox interrupt: only counted (the tick drains the aborts after
//                        one; the background polls both rings).
//   run_background_once  the bottom half, then the console (`status`, `reset`, `exit`,
//                        `help`; their answers queue and go out as the line takes them:
//                        hal/console.hpp). The bottom half reads the learner heartbeat
//                        (noted to the controller with the tick
//                        masked: a background that stops lets the watchdog trip, as a
//                        learner that stops does), attaches the links, runs the move-done
//                        detection over the tick's pose samples, tick by tick, and sends
//                        the MoveDone (after the status of its move), the trip reports and
//                        the status and heartbeat topics, and drains the set points
//                        (applied to the controller with the tick masked; a refused one
//                        answered at once). A background that falls behind loses nothing
//                        but statuses and time: a status due is superseded by the next;
//                        pose samples that find the ring full are counted and the
//                        detection starts again after them (the move is done later, never
//                        lost); a trip is reported when the background gets to it.
//   stop()               after `exit`, the tick stopped (firmware/common/board_image.hpp):
//                        amplifiers off, DACs 0 V, before the board returns to its monitor.
//                        The host's scheduler does not leave: there `exit` only answers.
//
// Single writer: the tick writes pose_samples_'s slots and head, poses_lost_, trips_,
// trip_resets_, publish_due_ (set), heartbeats_used_, doorbells_drained_, the
// controller's loop state; the background writes pose_samples_'s tail, publish_due_
// (cleared), the heartbeat noted, the move's state (move_pending_, apply()),
// extra_faults_, the links. The background reads what the tick writes, and writes what
// the tick reads, with the tick masked, for a copy or a set_target() at most.
//
// Amplifiers: off at start; on (holding position) at the first tick after the background
// read a new learner heartbeat. A trip latches them off until the console's `reset`; they come on
// again with the next heartbeat.
//
// Grip frame (SetPoint kGrip, MoveDone, ServoStatus as the learner reads it): grip X =
// axis X, grip Z = axis Z, grip Θ = axis Tilt, all in the servo's own zero. Y, Spin and
// Pan hold their targets. In the plant (host_sim/plant/plant.cpp) Tilt turns the table
// carrying the hole, so the peg's angle in the hole frame is -(Tilt + table error): the
// learner's Θ is the table angle, not the peg's angle relative to the hole.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/common/command_console.hpp"
#include "firmware/common/image_contract.hpp"
#include "firmware/common/links.hpp"
#include "firmware/common/send_failures.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/servo/axis_config.hpp"
#include "firmware/servo/move_done_detector.hpp"
#include "firmware/servo/servo_controller.hpp"
#include "hal/messaging/channel.hpp"
#include "hal/platform.hpp"
#include "hal/status.hpp"
#include "hal/time.hpp"

namespace mitpar::firmware::servo {

struct ServoImageConfig {
    ServoConfig servo = default_servo_config();
    MoveDoneConfig move_done{};
    std::uint32_t publish_every = 10;  // ticks between ServoStatus / heartbeat publishes
    unsigned drain_budget = 8;         // messages per ring per tick or background pass
};

struct ServoImageCounters {
    std::uint32_t set_points = 0;           // accepted
    std::uint32_t set_points_rejected = 0;  // refused by the controller or undecodable
    std::uint32_t moves_done = 0;
    std::uint32_t moves_timed_out = 0;  // of moves_done
    std::uint32_t overloads = 0;        // Abort messages from force_io
    std::uint32_t aborts_sent = 0;
    std::uint32_t bad_messages = 0;  // wrong type or failing decode
    // Pose samples of a followed move that found the ring full (the tick's).
    std::uint32_t poses_lost = 0;
    SendFailures send_failures{};        // the background's sends and publishes
    std::uint32_t enable_failures = 0;   // amplifiers not turned on at a fresh heartbeat
    std::uint32_t heartbeats_heard = 0;  // new learner heartbeat values (the background's)
    std::uint32_t doorbells = 0;
};

class ServoImage {
  public:
    explicit ServoImage(hal::ServoPlatform& platform, const ServoImageConfig& config = {});
    ServoImage(const ServoImage&) = delete;
    ServoImage& operator=(const ServoImage&) = delete;

    // The image contract (firmware/common/image_contract.hpp).
    hal::Status start();
    hal::Microseconds tick_period() const { return config_.servo.tick_period_us; }
    void on_tick();
    void on_doorbell() { ++counters_.doorbells; }
    void run_background_once();
    std::uint64_t progress() const { return progress_; }
    // After `exit`, once the console's answers are out (the board leaves its loop then).
    bool exit_requested() const;
    void stop() { controller_.disable(); }

    // For tests and the cell: read with the tick masked, or between scheduler instants.
    const ServoController& controller() const { return controller_; }
    const ServoImageCounters& counters() const { return counters_; }
    // All four links into the learner's and force_io's blocks are attached.
    bool peers_attached() const { return peers_.attached(); }

  private:
    // A tick as a status reports it, in the tick's units: taken by the background with the
    // tick masked (a publish, a move done, a trip), converted to units outside the mask.
    struct TickSnapshot {
        std::uint32_t tick = 0;
        std::uint32_t move_id = 0;
        ServoState state = ServoState::kUninitialised;
        AmplifierState amplifiers = AmplifierState::kOff;
        TripCause trip_cause = TripCause::kNone;
        std::uint32_t trip_resets = 0;
        AxisReadings readings{};
    };
    // One tick's pose (kPoseAxes) while a move is followed, for the move-done detection.
    // Word fields, set one by one (a whole AxisMotion copied into the slot is byte moves).
    struct PoseSample {
        std::uint32_t tick = 0;
        std::int32_t counts[kPoseAxisCount] = {};
        std::int32_t velocity_q16[kPoseAxisCount] = {};
        std::int32_t error_q8[kPoseAxisCount] = {};
        std::uint32_t at_target = 0;  // bit i: pose axis i
    };
    // The background takes them every pass (a few ms at most on the board).
    static constexpr std::uint32_t kMaxPoseSamples = 64;

    // The tick's part.
    void drain_aborts();  // the tick's, or the background's with the tick masked
    void sample_pose();   // while a move is pending and the servo runs
    void snapshot(TickSnapshot& out) const;

    // The background's part.
    void run_bottom_half();
    void read_heartbeat();
    static void on_set_point(void* context, const hal::messaging::Message& message);
    void apply(const protocol::SetPoint& set_point);
    void refuse(std::uint32_t move_id, const AxisPositions& target);
    void track_move();
    void send_move_done(const PoseSample& at, const MoveVerdict& verdict);
    void report_trip();
    // The ServoStatus of `at`, then the heartbeat.
    void publish(const TickSnapshot& at);
    static void on_command(void* context, const char* line, std::size_t length);
    void print_status();

    hal::ServoPlatform& platform_;
    ServoImageConfig config_;
    ServoController controller_;
    hal::messaging::RingConsumer aborts_{};         // drained by the tick
    hal::messaging::ReceiveEndpoint set_points_{};  // drained by the background
    TopicIn learner_heartbeat_{};
    RingLink to_learner_{};   // kServoEvents
    RingLink to_force_io_{};  // kMoveEvents
    TopicOut status_topic_{};
    TopicOut heartbeat_topic_{};
    PeerLinks<4> peers_;  // the four above
    CommandConsole console_;

    // The tick's.
    hal::Microseconds tick_time_ = 0;      // the clock at this tick (0: not read yet)
    std::uint32_t publish_countdown_ = 1;  // a countdown: a divide a tick costs more
    std::uint32_t heartbeats_used_ = 0;    // of counters_.heartbeats_heard, for enable()
    std::uint32_t doorbells_drained_ = 0;  // counters_.doorbells at the tick's last drain
    bool reset_requested_ = false;         // console -> tick
    std::uint32_t trip_resets_ = 0;
    ServoState last_state_ = ServoState::kUninitialised;
    std::uint32_t trips_ = 0;  // entries into kTripped
    bool publish_due_ = false;
    std::array<PoseSample, kMaxPoseSamples> pose_samples_{};
    std::uint32_t poses_head_ = 0;  // written by the tick
    std::uint32_t poses_tail_ = 0;  // written by the background
    // Set by apply(), cleared by a move done (the background, tick masked); read by the tick.
    bool move_pending_ = false;

    // The background's.
    MoveDoneDetector move_done_;
    std::uint32_t move_id_ = 0;
    float commanded_z_ = 0.0f;
    std::uint32_t poses_lost_seen_ = 0;
    bool all_attached_ = false;
    std::uint32_t trips_reported_ = 0;
    std::uint32_t extra_faults_ = 0;
    std::uint32_t heartbeat_counter_ = 0;
    bool exit_requested_ = false;

    std::uint64_t progress_ = 0;
    ServoImageCounters counters_{};
    char text_[2048] = {};
};
static_assert(BoardImage<ServoImage>);

}  // namespace mitpar::firmware::servo

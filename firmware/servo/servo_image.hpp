// The servo image: the six-axis controller on the servo board's devices, fed by the
// learner's set points and heartbeat and force_io's overload aborts, reporting moves
// that reached their set point, its status and its trips (firmware/protocol/cell_channels.hpp).
//
// Contexts (host_sim/engine/image_runner.hpp):
//   on_tick()            timer interrupt, 1 kHz: attach retries, drains the receive rings
//                        (set points, aborts), reads the learner heartbeat, the control
//                        tick, move-done detection, trip reports, status and heartbeat
//                        topics. Everything the controller sees happens here, so the
//                        controller needs no locking (its header's rule). On the board
//                        this ISR must save the 68881 context (servo_controller.hpp);
//                        the board's tick entry does.
//   on_doorbell()        mailbox interrupt: only counted; the tick drains within 1 ms,
//                        and draining here could preempt (or be preempted by) the tick.
//   run_background_once  the console (`status`, `reset`, `exit`, `help`), with the tick
//                        masked for the snapshot it prints.
//   stop()               after `exit`, the tick stopped (firmware/common/board_image.hpp):
//                        amplifiers off, DACs 0 V, before the board returns to its monitor.
//                        The host's scheduler does not leave: there `exit` only answers.
//
// Amplifiers: off at start; on (holding position) at the first tick that reads a new
// learner heartbeat. A trip latches them off until the console's `reset`; they come on
// again with the next heartbeat.
//
// Grip frame (SetPoint kGrip, MoveDone, ServoStatus as the learner reads it): grip X =
// axis X, grip Z = axis Z, grip Θ = axis Tilt, all in the servo's own zero. Y, Spin and
// Pan hold their targets. In the plant (host_sim/plant/plant.cpp) Tilt turns the table
// carrying the hole, so the peg's angle in the hole frame is -(Tilt + table error): the
// learner's Θ is the table angle, not the peg's angle relative to the hole.
#pragma once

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
    std::uint32_t attach_every = 10;   // ticks between attach tries of unattached links
    unsigned drain_budget = 8;         // messages per ring per tick
};

struct ServoImageCounters {
    std::uint32_t set_points = 0;           // accepted
    std::uint32_t set_points_rejected = 0;  // refused by the controller or undecodable
    std::uint32_t moves_done = 0;
    std::uint32_t moves_timed_out = 0;  // of moves_done
    std::uint32_t overloads = 0;        // Abort messages from force_io
    std::uint32_t aborts_sent = 0;
    std::uint32_t bad_messages = 0;  // wrong type or failing decode
    SendFailures send_failures{};
    std::uint32_t heartbeats_heard = 0;  // new learner heartbeat values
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
    bool exit_requested() const { return exit_requested_; }
    void stop() { controller_.disable(); }

    // For tests and the cell: read with the tick masked, or between scheduler instants.
    const ServoController& controller() const { return controller_; }
    const ServoImageCounters& counters() const { return counters_; }
    // All four links into the learner's and force_io's blocks are attached.
    bool peers_attached() const { return peers_.attached(); }

  private:
    static void on_message(void* context, const hal::messaging::Message& message);
    static void on_command(void* context, const char* line, std::size_t length);
    void apply(const protocol::SetPoint& set_point);
    void read_heartbeat(hal::Microseconds now);
    // What a tick reads the controller for beyond its own loop: a pending move to follow
    // while running, a trip not yet reported.
    bool following_move(ServoState state) const {
        return move_pending_ && state == ServoState::kRunning;
    }
    bool trip_to_report(ServoState state) const {
        return state == ServoState::kTripped && !trip_reported_;
    }
    void track_move();  // while following_move()
    void refuse(std::uint32_t move_id, const AxisPositions& target);
    void report_trip();  // while trip_to_report()
    // The ServoStatus and heartbeat topics, at most once a tick (a move done or a trip
    // reported publishes at once; the tick's periodic publish then has nothing newer).
    void publish();
    void print_status();

    hal::ServoPlatform& platform_;
    ServoImageConfig config_;
    ServoController controller_;
    hal::messaging::ReceiveEndpoint endpoint_{};
    TopicIn learner_heartbeat_{};
    RingLink to_learner_{};   // kServoEvents
    RingLink to_force_io_{};  // kMoveEvents
    TopicOut status_topic_{};
    TopicOut heartbeat_topic_{};
    PeerLinks<4> peers_;  // the four above
    CommandConsole console_;

    std::uint32_t ticks_ = 0;
    // Countdowns to the next attach try and publish (a divide a tick costs more).
    std::uint32_t attach_countdown_ = 1;
    std::uint32_t publish_countdown_ = 1;
    bool all_attached_ = false;
    bool heartbeat_fresh_ = false;
    bool move_pending_ = false;
    std::uint32_t move_id_ = 0;
    float commanded_z_ = 0.0f;
    MoveDoneDetector move_done_;
    std::uint32_t published_at_ = 0;  // ticks_ of the last publish
    std::uint32_t trip_resets_ = 0;
    bool trip_reported_ = false;
    bool reset_requested_ = false;  // console -> tick
    bool exit_requested_ = false;
    std::uint32_t extra_faults_ = 0;
    std::uint32_t heartbeat_counter_ = 0;
    std::uint64_t progress_ = 0;
    ServoImageCounters counters_{};
    char text_[2048] = {};
};
static_assert(BoardImage<ServoImage>);

}  // namespace mitpar::firmware::servo

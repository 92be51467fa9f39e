// The servo image alone in the cage: the test stands in for the learner (set points,
// heartbeat, reading its events) and force_io (its block, overload aborts).
#include "firmware/servo/servo_image.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <string>

#include "host_sim/engine/image_runner.hpp"
#include "tests/firmware/image_rig.hpp"

namespace mitpar::firmware::image_test {
namespace {

using servo::ServoImage;
using servo::ServoState;
using servo::TripCause;

constexpr SimTime kTick = kMillisecond;  // the servo's 1 kHz
constexpr SimTime kHeartbeatTimeout = 50 * kMillisecond;

struct ServoCell : CellRig {
    explicit ServoCell(const servo::ServoImageConfig& config = {})
        : image(cage.servo(), config), runner(engine::make_runner("servo", image, cage.servo())) {
        format_as(BoardId::kLearner, protocol::kLearnerDpram);
        format_as(BoardId::kForceIo, protocol::kForceIoDpram);
        scheduler.attach(BoardId::kServo, runner);
        scheduler.run_until(kMillisecond / 2);  // start(): the servo formats its block
        set_points = producer(dpram(BoardId::kServo), protocol::kSetPoints);
        aborts = producer(dpram(BoardId::kServo), protocol::kServoAborts);
        learner_events = consumer(dpram(BoardId::kLearner), protocol::kServoEvents);
        move_events = consumer(dpram(BoardId::kForceIo), protocol::kMoveEvents);
        heartbeat.emplace(*this, dpram(BoardId::kServo), protocol::kLearnerHeartbeat);
    }

    // The learner's heartbeat every 10 ms (5 per servo timeout) until `until`.
    void run_with_heartbeat(SimTime until) {
        while (scheduler.now() < until) {
            heartbeat->publish(
                protocol::Heartbeat{BoardId::kLearner, ++beats, protocol::kHeartbeatRunning});
            last_beat = scheduler.now();
            scheduler.run_until(std::min(until, scheduler.now() + 10 * kMillisecond));
        }
    }

    // Runs (no heartbeat) until the amplifiers are off, at most to `limit`.
    SimTime run_until_amplifiers_off(SimTime limit) {
        auto off = [this] { return !amplifiers_on(); };
        return run_until(limit, off);
    }

    protocol::SetPoint grip_move(std::uint32_t id, float x, float z, float theta) {
        protocol::SetPoint sp;
        sp.move_id = id;
        sp.frame = protocol::SetPointFrame::kGrip;
        sp.grip_x_in = x;
        sp.grip_z_in = z;
        sp.grip_theta_rad = theta;
        return sp;
    }

    ServoImage image;
    engine::ImageAdapter<ServoImage> runner;
    msg::RingProducer set_points, aborts;
    msg::RingConsumer learner_events, move_events;
    std::optional<TopicStandIn> heartbeat;
    std::uint32_t beats = 0;
    SimTime last_beat = 0;
};

TEST(ServoImage, AmplifiersComeOnWithTheLearnersHeartbeatAndThePeersAttach) {
    ServoCell cell;
    cell.scheduler.run_until(20 * kMillisecond);
    EXPECT_FALSE(cell.amplifiers_on());  // no heartbeat yet
    EXPECT_TRUE(cell.image.peers_attached());
    cell.run_with_heartbeat(40 * kMillisecond);
    EXPECT_TRUE(cell.amplifiers_on());
    EXPECT_EQ(cell.image.controller().state(), ServoState::kRunning);
}

TEST(ServoImage, AttachesToAPeerFormattedAfterItStarted) {
    CellRig rig;
    ServoImage image(rig.cage.servo());
    auto runner = engine::make_runner("servo", image, rig.cage.servo());
    rig.scheduler.attach(BoardId::kServo, runner);
    rig.scheduler.run_until(30 * kMillisecond);
    EXPECT_FALSE(image.peers_attached());  // kNotReady at boot is normal
    rig.format_as(BoardId::kLearner, protocol::kLearnerDpram);
    rig.format_as(BoardId::kForceIo, protocol::kForceIoDpram);
    rig.scheduler.run_until(50 * kMillisecond);
    EXPECT_TRUE(image.peers_attached());
}

TEST(ServoImage, SetPointMovesThePlantAndReportsTheMoveDone) {
    ServoCell cell;
    cell.run_with_heartbeat(20 * kMillisecond);
    ASSERT_EQ(push(cell.set_points, cell.grip_move(7, 0.1f, -0.05f, 0.0f)), hal::Status::kOk);
    cell.run_with_heartbeat(400 * kMillisecond);
    // The thesis's acceptable servo error, 0.002 in, against the plant's stiction: the PD has
    // no integral action, so only its stiffness holds it (axis_config.cpp).
    EXPECT_NEAR(cell.cage.plant().axis(hal::Axis::kX).position(), 0.1, 0.002);
    EXPECT_NEAR(cell.cage.plant().axis(hal::Axis::kZ).position(), -0.05, 0.002);
    EXPECT_EQ(cell.image.counters().set_points, 1u);

    const auto to_force_io = of_type<protocol::MoveDone>(drain(cell.move_events));
    const auto to_learner = of_type<protocol::MoveDone>(drain(cell.learner_events));
    ASSERT_EQ(to_force_io.size(), 1u);
    ASSERT_EQ(to_learner.size(), 1u);
    EXPECT_EQ(to_force_io[0], to_learner[0]);
    EXPECT_EQ(to_force_io[0].move_id, 7u);
    EXPECT_FLOAT_EQ(to_force_io[0].commanded_z_in, -0.05f);
    EXPECT_NEAR(to_force_io[0].grip_x_in, cell.cage.plant().axis(hal::Axis::kX).position(), 0.001);
    EXPECT_NEAR(to_force_io[0].grip_z_in, cell.cage.plant().axis(hal::Axis::kZ).position(), 0.001);

    protocol::ServoStatus status;
    ASSERT_TRUE(read_topic(cell, cell.dpram(BoardId::kLearner), protocol::kServoStatus, status));
    EXPECT_EQ(status.move_id, 7u);
    // A later status: the axis may have crept within the 3-count band that ended the move.
    EXPECT_NEAR(status.position[0], to_learner[0].grip_x_in, 0.001);
    EXPECT_EQ(status.amplifiers_enabled, 0x3Fu);
    EXPECT_EQ(status.faults, 0u);
    protocol::Heartbeat servo_beat;
    ASSERT_TRUE(
        read_topic(cell, cell.dpram(BoardId::kLearner), protocol::kServoHeartbeat, servo_beat));
    EXPECT_EQ(servo_beat.board, BoardId::kServo);
    EXPECT_GT(servo_beat.counter, 30u);
}

TEST(ServoImage, CorrectiveStepsArriveWithinTheServoErrorSpec) {
    // One corrective move of each kind the learner makes (0.010 in of X, 0.001 rad of Θ,
    // 0.025 in of Z): each ends within 0.002 in or rad of its target and is reported done.
    ServoCell cell;
    cell.run_with_heartbeat(20 * kMillisecond);
    const float steps[][3] = {
        {0.010f, 0.0f, 0.0f}, {0.010f, 0.0f, 0.001f}, {0.010f, -0.025f, 0.001f}};
    std::uint32_t id = 20;
    for (const auto& s : steps) {
        ASSERT_EQ(push(cell.set_points, cell.grip_move(++id, s[0], s[1], s[2])), hal::Status::kOk);
        cell.run_with_heartbeat(cell.scheduler.now() + 300 * kMillisecond);
        plant::Plant& p = cell.cage.plant();
        EXPECT_NEAR(p.axis(hal::Axis::kX).position(), s[0], 0.002) << "move " << id;
        EXPECT_NEAR(p.axis(hal::Axis::kZ).position(), s[1], 0.002) << "move " << id;
        EXPECT_NEAR(p.axis(hal::Axis::kTilt).position(), s[2], 0.0005) << "move " << id;
        const auto done = of_type<protocol::MoveDone>(drain(cell.learner_events));
        ASSERT_EQ(done.size(), 1u) << "move " << id;
        EXPECT_EQ(done[0].move_id, id);
        EXPECT_EQ(done[0].flags & protocol::kMoveTimedOut, 0u);
    }
    EXPECT_EQ(cell.image.counters().moves_timed_out, 0u);
}

TEST(ServoImage, AMoveThatNeverComesToRestIsDoneAtTheTimeoutAndFlagged) {
    // Tolerances nothing can meet stand in for an axis hunting for ever: the servo still
    // reports the move done, timeout_ticks after its set point arrived, so the cell goes on.
    servo::ServoImageConfig config;
    config.move_done.position_in = -1.0f;
    config.move_done.position_rad = -1.0f;
    config.move_done.still_band_counts = -1;
    config.move_done.timeout_ticks = 500;
    ServoCell cell(config);
    cell.run_with_heartbeat(20 * kMillisecond);
    ASSERT_EQ(push(cell.set_points, cell.grip_move(9, 0.01f, 0.0f, 0.0f)), hal::Status::kOk);
    cell.run_with_heartbeat(cell.scheduler.now() + 400 * kMillisecond);
    EXPECT_TRUE(of_type<protocol::MoveDone>(drain(cell.learner_events)).empty());
    cell.run_with_heartbeat(cell.scheduler.now() + 300 * kMillisecond);
    const auto done = of_type<protocol::MoveDone>(drain(cell.learner_events));
    ASSERT_EQ(done.size(), 1u);
    EXPECT_EQ(done[0].move_id, 9u);
    EXPECT_EQ(done[0].flags, protocol::kMoveTimedOut);
    EXPECT_EQ(cell.image.counters().moves_timed_out, 1u);
}

TEST(ServoImage, SetPointOutsideTravelIsRejectedAndFlagged) {
    ServoCell cell;
    cell.run_with_heartbeat(20 * kMillisecond);
    ASSERT_EQ(push(cell.set_points, cell.grip_move(3, 50.0f, 0.0f, 0.0f)), hal::Status::kOk);
    cell.run_with_heartbeat(60 * kMillisecond);
    EXPECT_EQ(cell.image.counters().set_points_rejected, 1u);
    EXPECT_NEAR(cell.cage.plant().axis(hal::Axis::kX).position(), 0.0, 0.003);
    protocol::ServoStatus status;
    ASSERT_TRUE(read_topic(cell, cell.dpram(BoardId::kLearner), protocol::kServoStatus, status));
    EXPECT_NE(status.faults & protocol::kFaultSetPointRejected, 0u);
    // The learner hears at once that move 3 will never be done, and why.
    const auto refused = of_type<protocol::Abort>(drain(cell.learner_events));
    ASSERT_EQ(refused.size(), 1u);
    EXPECT_EQ(refused[0].reason, protocol::AbortReason::kMoveRejected);
    EXPECT_EQ(refused[0].source, BoardId::kServo);
    EXPECT_EQ(refused[0].move_id, 3u);
    EXPECT_EQ(refused[0].component, protocol::Component::kAxisX);
    EXPECT_FLOAT_EQ(refused[0].value, 50.0f);
    EXPECT_FLOAT_EQ(refused[0].limit, 6.0f);
}

TEST(ServoImage, LearnerHeartbeatStoppedTurnsTheAmplifiersOffWithinTwoTicks) {
    ServoCell cell;
    cell.run_with_heartbeat(100 * kMillisecond);
    ASSERT_TRUE(cell.amplifiers_on());
    const SimTime deadline = cell.last_beat + kHeartbeatTimeout;
    cell.scheduler.run_until(deadline - 2 * kTick);
    EXPECT_TRUE(cell.amplifiers_on()) << "tripped before the timeout";
    const SimTime off = cell.run_until_amplifiers_off(deadline + 20 * kTick);
    EXPECT_FALSE(cell.amplifiers_on());
    EXPECT_LE(off, deadline + 2 * kTick);
    EXPECT_EQ(cell.image.controller().trip().cause, TripCause::kHeartbeatLost);

    cell.scheduler.run_for(5 * kMillisecond);
    const auto aborts = of_type<protocol::Abort>(drain(cell.learner_events));
    ASSERT_EQ(aborts.size(), 1u);
    EXPECT_EQ(aborts[0].reason, protocol::AbortReason::kHeartbeatLost);
    EXPECT_EQ(aborts[0].source, BoardId::kServo);
    EXPECT_EQ(aborts[0].component, protocol::Component::kLink);
}

TEST(ServoImage, ForceOverloadAbortTurnsTheAmplifiersOffWithinTwoTicks) {
    ServoCell cell;
    cell.run_with_heartbeat(60 * kMillisecond);
    ASSERT_TRUE(cell.amplifiers_on());
    protocol::Abort overload{protocol::AbortReason::kForceOverload,
                             BoardId::kForceIo,
                             protocol::Component::kFz,
                             61.0f,
                             50.0f,
                             0};
    const SimTime sent = cell.scheduler.now();
    ASSERT_EQ(push(cell.aborts, overload), hal::Status::kOk);
    const SimTime off = cell.run_until_amplifiers_off(sent + 20 * kTick);
    EXPECT_FALSE(cell.amplifiers_on());
    EXPECT_LE(off, sent + 2 * kTick);
    EXPECT_EQ(cell.image.controller().trip().cause, TripCause::kForceOverload);
    EXPECT_EQ(cell.image.counters().overloads, 1u);
}

TEST(ServoImage, FrozenEncoderTurnsTheAmplifiersOffWithinTwoTicksOfDetection) {
    ServoCell cell;
    cell.run_with_heartbeat(30 * kMillisecond);
    cell.scheduler.faults().freeze_encoder(cell.scheduler.now() + 1, 0);
    ASSERT_EQ(push(cell.set_points, cell.grip_move(9, 1.0f, 0.0f, 0.0f)), hal::Status::kOk);
    // The detector needs 25 ticks of a large drive with no count change; keep the
    // heartbeat going so that nothing else trips.
    SimTime tripped = 0;
    while (cell.scheduler.now() < 300 * kMillisecond && tripped == 0) {
        cell.heartbeat->publish(protocol::Heartbeat{BoardId::kLearner, ++cell.beats, 1});
        auto is_tripped = [&] { return cell.image.controller().state() == ServoState::kTripped; };
        const SimTime t = cell.run_until(cell.scheduler.now() + 10 * kMillisecond, is_tripped);
        tripped = is_tripped() ? t : 0;
    }
    ASSERT_NE(tripped, 0u) << "no trip";
    EXPECT_EQ(cell.image.controller().trip().cause, TripCause::kFrozenEncoder);
    EXPECT_EQ(cell.image.controller().trip().axis, 0u);
    const SimTime off = cell.run_until_amplifiers_off(tripped + 20 * kTick);
    EXPECT_LE(off, tripped + 2 * kTick);

    cell.scheduler.run_for(3 * kMillisecond);
    const auto aborts = of_type<protocol::Abort>(drain(cell.learner_events));
    ASSERT_EQ(aborts.size(), 1u);
    EXPECT_EQ(aborts[0].reason, protocol::AbortReason::kServoFault);
    EXPECT_EQ(aborts[0].component, protocol::Component::kAxisX);
    EXPECT_EQ(aborts[0].move_id, 9u);
}

TEST(ServoImage, ConsoleAnswersStatusAndReset) {
    ServoCell cell;
    cell.run_with_heartbeat(20 * kMillisecond);
    auto& duart = cell.cage.console(BoardId::kServo);
    // The answers queue and go out as the 9600 baud line takes them (hal/console.hpp):
    // each within a tenth of a second of simulated time.
    auto answered = [&](const char* line, const char* answer) {
        const std::size_t from = duart.transmitted().size();
        duart.push_input(line);
        const SimTime by = cell.scheduler.now() + 100 * kMillisecond;
        while (cell.scheduler.now() < by &&
               duart.transmitted().find(answer, from) == std::string::npos) {
            cell.run_with_heartbeat(cell.scheduler.now() + kMillisecond);
        }
        return duart.transmitted().find(answer, from) != std::string::npos;
    };
    EXPECT_TRUE(answered("status\n", "moves: ")) << duart.transmitted();
    const std::string text = duart.transmitted();
    EXPECT_NE(text.find("servo> "), std::string::npos);
    EXPECT_NE(text.find("running"), std::string::npos) << text;
    EXPECT_TRUE(answered("bogus\n", "error: unknown command")) << duart.transmitted();
}

// What the board's loop does on `exit` (firmware/common/board_image.hpp): the tick
// stopped, then the image's stop().
TEST(ServoImage, ExitAsksToLeaveAndStopTurnsTheAmplifiersOffAndTheDacsToZero) {
    ServoCell cell;
    cell.run_with_heartbeat(30 * kMillisecond);
    ASSERT_TRUE(cell.amplifiers_on());
    ASSERT_EQ(push(cell.set_points, cell.grip_move(1, 0.1f, 0.0f, 0.0f)), hal::Status::kOk);
    auto& duart = cell.cage.console(BoardId::kServo);
    duart.push_input("exit\n");
    cell.run_with_heartbeat(35 * kMillisecond);
    EXPECT_NE(duart.transmitted().find("amplifiers off; back to the monitor"), std::string::npos);
    ASSERT_TRUE(cell.image.exit_requested());
    EXPECT_TRUE(cell.amplifiers_on());            // until the board's loop stops the image
    EXPECT_NE(cell.cage.dt1406().volts(0), 0.0);  // X drives towards its new target
    cell.cage.servo().tick.stop();
    cell.image.stop();
    EXPECT_FALSE(cell.amplifiers_on());
    for (unsigned channel = 0; channel < hal::kAxisCount; ++channel) {
        EXPECT_EQ(cell.cage.dt1406().volts(channel), 0.0) << "channel " << channel;
    }
}

}  // namespace
}  // namespace mitpar::firmware::image_test

// The force/IO image alone in the cage on the plant's JR3 stream: the test stands in for
// the learner (offset requests, reading its events) and the servo (move-done events,
// reading its abort ring).
#include "firmware/force_io/force_io_image.hpp"

#include <gtest/gtest.h>

#include "host_sim/engine/image_runner.hpp"
#include "tests/firmware/image_rig.hpp"

namespace mitpar::firmware::image_test {
namespace {

using force_io::ForceIoImage;
using force_io::ForceIoImageConfig;

ForceIoImageConfig plant_config(engine::CageModel& cage) {
    ForceIoImageConfig config;
    config.service.calibration = cage.plant().config().sensor.calibration();
    return config;
}

struct ForceIoCell : CellRig {
    ForceIoCell()
        : image(cage.force_io(), plant_config(cage)),
          runner(engine::make_runner("force_io", image, cage.force_io())) {
        format_as(BoardId::kLearner, protocol::kLearnerDpram);
        format_as(BoardId::kServo, protocol::kServoDpram);
        scheduler.attach(BoardId::kForceIo, runner);
        scheduler.run_until(kMillisecond / 2);
        commands = producer(dpram(BoardId::kForceIo), protocol::kForceCommands);
        moves = producer(dpram(BoardId::kForceIo), protocol::kMoveEvents);
        learner_events = consumer(dpram(BoardId::kLearner), protocol::kForceEvents);
        servo_aborts = consumer(dpram(BoardId::kServo), protocol::kServoAborts);
    }

    ForceIoImage image;
    engine::ImageAdapter<ForceIoImage> runner;
    msg::RingProducer commands, moves;
    msg::RingConsumer learner_events, servo_aborts;
};

TEST(ForceIoImage, OffsetResetRequestIsAnswered) {
    ForceIoCell cell;
    cell.scheduler.run_until(50 * kMillisecond);
    EXPECT_TRUE(cell.image.peers_attached());
    ASSERT_EQ(push(cell.commands, protocol::ForceCommand{protocol::ForceOp::kOffsetReset, 4}),
              hal::Status::kOk);
    cell.scheduler.run_until(1000 * kMillisecond);
    const auto replies = of_type<protocol::OffsetResetDone>(drain(cell.learner_events));
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_EQ(replies[0].assembly, 4u);
    EXPECT_EQ(replies[0].result, protocol::OffsetResult::kOk);
    protocol::Heartbeat beat;
    ASSERT_TRUE(read_topic(cell, cell.dpram(BoardId::kLearner), protocol::kForceIoHeartbeat, beat));
    EXPECT_EQ(beat.board, BoardId::kForceIo);
    EXPECT_GT(beat.counter, 50u);
}

TEST(ForceIoImage, MoveDoneLeadsToSettledWithTheServosGrip) {
    ForceIoCell cell;
    ASSERT_EQ(push(cell.commands, protocol::ForceCommand{protocol::ForceOp::kOffsetReset, 1}),
              hal::Status::kOk);
    cell.scheduler.run_until(1000 * kMillisecond);
    const protocol::MoveDone done{
        12, -0.1f, 0.01f, -0.098f, 0.002f, 900, protocol::kMoveInPosition};
    ASSERT_EQ(push(cell.moves, done), hal::Status::kOk);
    cell.scheduler.run_until(2000 * kMillisecond);
    const auto events = drain(cell.learner_events);
    const auto settled = of_type<protocol::Settled>(events);
    ASSERT_EQ(settled.size(), 1u);
    EXPECT_EQ(settled[0].move_id, 12u);
    EXPECT_GT(settled[0].samples, 0u);
    EXPECT_FLOAT_EQ(settled[0].grip_x_in, 0.01f);
    EXPECT_FLOAT_EQ(settled[0].grip_z_in, -0.098f);
    EXPECT_FLOAT_EQ(settled[0].grip_theta_rad, 0.002f);
    EXPECT_FLOAT_EQ(settled[0].z_in, -0.098f);
    // No contact (the peg is above the hole): the offsets leave about nothing.
    EXPECT_NEAR(settled[0].mean.fx, 0.0f, 0.05f);
    EXPECT_NEAR(settled[0].mean.fz, 0.0f, 0.05f);
    EXPECT_TRUE(of_type<protocol::Abort>(events).empty());
}

TEST(ForceIoImage, Jr3DisconnectAbortsOnBothRings) {
    ForceIoCell cell;
    cell.scheduler.run_until(100 * kMillisecond);
    EXPECT_TRUE(of_type<protocol::Abort>(drain(cell.learner_events)).empty());
    cell.scheduler.faults().disconnect_jr3(cell.scheduler.now() + 1);
    cell.scheduler.run_until(300 * kMillisecond);
    const auto to_learner = of_type<protocol::Abort>(drain(cell.learner_events));
    const auto to_servo = of_type<protocol::Abort>(drain(cell.servo_aborts));
    ASSERT_EQ(to_learner.size(), 1u);
    ASSERT_EQ(to_servo.size(), 1u);
    EXPECT_EQ(to_learner[0], to_servo[0]);
    EXPECT_EQ(to_learner[0].reason, protocol::AbortReason::kSensorFault);
    EXPECT_EQ(to_learner[0].source, BoardId::kForceIo);
    EXPECT_EQ(to_learner[0].component, protocol::Component::kLink);
}

TEST(ForceIoImage, SaturatedChannelAbortsAsAnOverload) {
    // Full scale or more on a channel: the learner and servo treat it as the overload it is
    // (the series goes on after the servo's reset), not as a sensor fault ending it.
    ForceIoCell cell;
    cell.scheduler.run_until(100 * kMillisecond);
    EXPECT_TRUE(of_type<protocol::Abort>(drain(cell.learner_events)).empty());
    cell.scheduler.faults().saturate_jr3(cell.scheduler.now() + 1, 4);  // raw channel 4: My
    cell.scheduler.run_until(300 * kMillisecond);
    const auto to_learner = of_type<protocol::Abort>(drain(cell.learner_events));
    const auto to_servo = of_type<protocol::Abort>(drain(cell.servo_aborts));
    ASSERT_EQ(to_learner.size(), 1u);
    ASSERT_EQ(to_servo.size(), 1u);
    EXPECT_EQ(to_learner[0].reason, protocol::AbortReason::kForceOverload);
    EXPECT_EQ(to_learner[0].component, protocol::Component::kMy);
}

TEST(ForceIoImage, ConsoleAnswersStatus) {
    ForceIoCell cell;
    cell.scheduler.run_until(20 * kMillisecond);
    auto& duart = cell.cage.console(BoardId::kForceIo);
    duart.push_input("status\n");
    cell.scheduler.run_until(60 * kMillisecond);
    EXPECT_NE(duart.transmitted().find("force_io> "), std::string::npos);
    EXPECT_GT(duart.transmitted().size(), 40u) << duart.transmitted();
}

}  // namespace
}  // namespace mitpar::firmware::image_test

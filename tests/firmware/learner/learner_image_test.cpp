// The learner image alone in the cage: the test stands in for the servo and force/IO
// boards (their blocks formatted as they would, their heartbeats published) and for the
// host reading the memory board's assembly log, and types at the learner's terminal.
#include "firmware/learner/learner_image.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>

#include "host_sim/engine/image_runner.hpp"
#include "tests/firmware/image_rig.hpp"

namespace mitpar::firmware::image_test {
namespace {

using learner::LearnerImage;

struct LearnerCell : CellRig {
    LearnerCell()
        : image(std::make_unique<LearnerImage>(cage.learner())),
          runner(engine::make_runner("learner", *image, cage.learner())) {
        format_as(BoardId::kServo, protocol::kServoDpram);
        format_as(BoardId::kForceIo, protocol::kForceIoDpram);
        scheduler.attach(BoardId::kLearner, runner);
        scheduler.run_until(kMillisecond);
        set_points = consumer(dpram(BoardId::kServo), protocol::kSetPoints);
        force_commands = consumer(dpram(BoardId::kForceIo), protocol::kForceCommands);
        log = consumer(cage.processor(BoardId::kLearner).memory_board, protocol::kAssemblyLog);
        force_events = producer(dpram(BoardId::kLearner), protocol::kForceEvents);
        // The learner formats its block when it starts: attach the stand-ins after that.
        servo_heartbeat.emplace(*this, dpram(BoardId::kLearner), protocol::kServoHeartbeat);
        force_io_heartbeat.emplace(*this, dpram(BoardId::kLearner), protocol::kForceIoHeartbeat);
    }

    // The peers' heartbeats, as a live servo and force/IO board would publish them.
    void beat(std::uint32_t counter) {
        servo_heartbeat->publish(
            protocol::Heartbeat{BoardId::kServo, counter, protocol::kHeartbeatRunning});
        force_io_heartbeat->publish(
            protocol::Heartbeat{BoardId::kForceIo, counter, protocol::kHeartbeatRunning});
    }
    // Runs `duration` with the peers beating every 10 ms.
    void run_alive(SimTime duration) {
        const SimTime end = scheduler.now() + duration;
        while (scheduler.now() < end) {
            beat(++beats);
            scheduler.run_until(scheduler.now() + 10 * kMillisecond);
        }
    }
    std::string type(const std::string& line) {
        const std::size_t before = cage.console(BoardId::kLearner).transmitted().size();
        cage.console(BoardId::kLearner).push_input(line + "\r\n");
        run_alive(50 * kMillisecond);
        return cage.console(BoardId::kLearner).transmitted().substr(before);
    }

    std::unique_ptr<LearnerImage> image;  // large (two 4,096-state tables): not on the stack
    engine::ImageAdapter<LearnerImage> runner;
    msg::RingConsumer set_points, force_commands, log;
    msg::RingProducer force_events;
    std::optional<TopicStandIn> servo_heartbeat;
    std::optional<TopicStandIn> force_io_heartbeat;
    std::uint32_t beats = 0;
};

TEST(LearnerImage, StartAnnouncesTheAssemblyAndAsksForAnOffsetReset) {
    LearnerCell cell;
    cell.run_alive(50 * kMillisecond);
    EXPECT_TRUE(cell.image->peers_attached());
    const std::string reply = cell.type("start 1");
    EXPECT_NE(reply.find("learner> "), std::string::npos) << reply;

    const auto records = of_type<protocol::AssemblyRecord>(drain(cell.log));
    ASSERT_EQ(records.size(), 1u);
    EXPECT_EQ(records[0].outcome, protocol::AssemblyOutcome::kStarted);
    EXPECT_EQ(records[0].number, 1u);
    const auto commands = of_type<protocol::ForceCommand>(drain(cell.force_commands));
    ASSERT_EQ(commands.size(), 1u);
    EXPECT_EQ(commands[0].op, protocol::ForceOp::kOffsetReset);
    EXPECT_EQ(commands[0].assembly, 1u);

    // Zeroed: the first move of the assembly goes to the servo.
    ASSERT_EQ(push(cell.force_events, protocol::OffsetResetDone{1, protocol::OffsetResult::kOk}),
              hal::Status::kOk);
    cell.run_alive(20 * kMillisecond);
    const auto moves = of_type<protocol::SetPoint>(drain(cell.set_points));
    ASSERT_EQ(moves.size(), 1u);
    EXPECT_NE(moves[0].move_id, 0u);
    protocol::Heartbeat beat;
    ASSERT_TRUE(read_topic(cell, cell.dpram(BoardId::kServo), protocol::kLearnerHeartbeat, beat));
    EXPECT_EQ(beat.board, BoardId::kLearner);
}

TEST(LearnerImage, ASilentForceIoBoardEndsTheSeries) {
    LearnerCell cell;
    cell.run_alive(50 * kMillisecond);
    cell.type("start 3");
    ASSERT_TRUE(cell.image->service().running());
    // Only the servo keeps beating: force/IO stalls.
    for (int i = 0; i < 40; ++i) {
        cell.servo_heartbeat->publish(
            protocol::Heartbeat{BoardId::kServo, ++cell.beats, protocol::kHeartbeatRunning});
        cell.scheduler.run_until(cell.scheduler.now() + 10 * kMillisecond);
    }
    EXPECT_FALSE(cell.image->service().running());
    EXPECT_EQ(cell.image->counters().peers_lost, 1u);
    const auto records = of_type<protocol::AssemblyRecord>(drain(cell.log));
    ASSERT_FALSE(records.empty());
    EXPECT_EQ(records.back().outcome, protocol::AssemblyOutcome::kAborted);
}

TEST(LearnerImage, ConsoleAnswersStatusAndRefusesBadInput) {
    LearnerCell cell;
    cell.run_alive(20 * kMillisecond);
    const std::string status = cell.type("status");
    EXPECT_NE(status.find("learner> "), std::string::npos) << status;
    const std::string bad = cell.type("start 0");
    EXPECT_NE(bad.find("error: "), std::string::npos) << bad;
    EXPECT_FALSE(cell.image->service().running());
}

}  // namespace
}  // namespace mitpar::firmware::image_test

// The lockstep scheduler: ticks, doorbells, shared memory and the closed loop through the
// real drivers, the device models and the plant; the watchdog; sim time only.
#include "host_sim/engine/scheduler.hpp"

#include <gtest/gtest.h>

#include <string>

#include "tests/host_sim/engine/dummy_images.hpp"
#include "tests/host_sim/engine/engine_fixture.hpp"

namespace mitpar::engine::test {
namespace {

using hal::BoardId;

TEST(Scheduler, TickArrivesAtTheProgrammedMc68230PeriodInSimTime) {
    for (const hal::Microseconds period : {1000u, 500u, 250u}) {
        Rig rig;
        DummyServo servo(rig.cage.servo(), period);
        servo.keep_tick_times(64);
        auto runner = make_runner("servo", servo, rig.cage.servo());
        rig.scheduler.attach(BoardId::kServo, runner);
        const RunResult result = rig.scheduler.run_until(20 * kMillisecond + 1);
        ASSERT_EQ(result.reason, StopReason::kTimeLimit) << result.message;
        // The PI/T period is a whole number of 4 us prescaled clocks: 250 us runs at 252.
        const hal::Microseconds actual = rig.cage.servo().tick.period();
        EXPECT_EQ(actual, period == 250 ? 252u : period);
        ASSERT_EQ(servo.ticks(), 20'000 / actual);
        for (std::size_t i = 0; i < servo.tick_times().size(); ++i) {
            EXPECT_EQ(servo.tick_times()[i], (i + 1) * actual) << "tick " << i;
        }
        EXPECT_EQ(rig.cage.pit(board::cage::kServoTickPit).zero_detects(), servo.ticks());
    }
}

TEST(Scheduler, DoorbellFromOneImageReachesTheOthersHandlerThroughTheMailbox) {
    Rig rig;
    ScriptedPair pair(rig, BoardId::kServo, BoardId::kLearner);
    ScriptedImage& sender = pair.first;
    ScriptedImage& receiver = pair.second;
    sender.on_background = [](hal::ProcessorPlatform& p, std::uint64_t pass) {
        if (pass == 3) {
            EXPECT_EQ(p.mailbox.ring(BoardId::kLearner), hal::Status::kOk);
        }
    };
    rig.scheduler.run_until(5 * kMillisecond);
    EXPECT_EQ(rig.cage.mailbox(BoardId::kLearner).ring_count(), 1u);
    ASSERT_EQ(receiver.doorbells(), 1u);
    EXPECT_EQ(receiver.doorbell_times()[0], 750u);  // the sender's fourth pass, same instant
    EXPECT_FALSE(rig.cage.mailbox(BoardId::kLearner).pending());  // the driver acknowledged
    EXPECT_EQ(sender.doorbells(), 0u);
}

TEST(Scheduler, SharedWindowWrittenByOneImageIsReadByAnother) {
    Rig rig;
    ScriptedPair pair(rig, BoardId::kForceIo, BoardId::kLearner);
    ScriptedImage& writer = pair.first;
    ScriptedImage& reader = pair.second;
    std::uint32_t seen = 0;
    writer.on_background = [](hal::ProcessorPlatform& p, std::uint64_t pass) {
        p.own_dpram.store(100, 0x5000 + static_cast<std::uint32_t>(pass));
        p.peer_dpram[hal::index_of(BoardId::kLearner)].store(7, 0xBEEF);
        p.memory_board.store(3, 0xFEED);
    };
    reader.on_background = [&seen](hal::ProcessorPlatform& p, std::uint64_t) {
        seen = p.peer_dpram[hal::index_of(BoardId::kForceIo)].load(100);
    };
    rig.scheduler.run_until(10 * kMillisecond);
    EXPECT_EQ(seen, 0x5000u + writer.passes() - 1);
    EXPECT_EQ(rig.cage.learner().own_dpram.load(7), 0xBEEFu);
    EXPECT_EQ(rig.cage.servo().memory_board.load(3), 0xFEEDu);
}

TEST(Scheduler, ServoImageDrivesTheAxisAndTheEncoderFollowsInClosedLoop) {
    Rig rig;
    DummyServo servo(rig.cage.servo());
    servo.drive(0, 2000);  // X: 0.5 in
    auto runner = make_runner("servo", servo, rig.cage.servo());
    rig.scheduler.attach(BoardId::kServo, runner);
    rig.scheduler.run_until(2 * kSecond);
    const std::int32_t plant_counts = rig.cage.plant().encoder_counts(hal::Axis::kX);
    EXPECT_NEAR(plant_counts, 2000, 50);
    EXPECT_NEAR(rig.cage.plant().axis(hal::Axis::kX).position(), 0.5, 0.02);
    EXPECT_EQ(servo.counts(0), plant_counts);  // read through the Whedco driver and model
    EXPECT_EQ(servo.counts(1), 0);             // Y was not driven
    EXPECT_EQ(servo.errors(), 0u);
}

TEST(Scheduler, WithAmplifiersOffTheSameCommandsMoveNothing) {
    Rig rig;
    DummyServo servo(rig.cage.servo());
    servo.set_enables(0);
    servo.drive(0, 2000);
    auto runner = make_runner("servo", servo, rig.cage.servo());
    rig.scheduler.attach(BoardId::kServo, runner);
    rig.scheduler.run_until(200 * kMillisecond);
    EXPECT_NE(rig.cage.dt1406().counts(0), 0);
    EXPECT_EQ(rig.cage.plant().encoder_counts(hal::Axis::kX), 0);
}

TEST(Scheduler, WatchdogNamesTheStalledImageInsteadOfHanging) {
    SchedulerConfig config;
    config.watchdog_timeout = 50 * kMillisecond;
    Rig rig(1, config);
    DummyServo servo(rig.cage.servo());
    DummyForceIo force_io(rig.cage.force_io());
    auto s = make_runner("servo", servo, rig.cage.servo());
    auto f = make_runner("force_io", force_io, rig.cage.force_io());
    rig.scheduler.attach(BoardId::kServo, s);
    rig.scheduler.attach(BoardId::kForceIo, f);
    rig.scheduler.faults().stall_image(20 * kMillisecond, BoardId::kForceIo);
    const RunResult result = rig.scheduler.run_until(10 * kSecond);
    ASSERT_EQ(result.reason, StopReason::kStalled);
    EXPECT_EQ(result.board, BoardId::kForceIo);
    EXPECT_EQ(result.time, 70 * kMillisecond);
    EXPECT_NE(result.message.find("'force_io' on the force_io board"), std::string::npos)
        << result.message;
    EXPECT_NE(result.message.find("last at 20.000 ms"), std::string::npos) << result.message;
    EXPECT_EQ(result.message.find("servo"), std::string::npos) << result.message;
}

TEST(Scheduler, WatchdogAlsoCatchesAnImageThatRunsButStopsProgressing) {
    SchedulerConfig config;
    config.watchdog_timeout = 30 * kMillisecond;
    Rig rig(1, config);
    ScriptedImage learner(rig.cage.learner());
    learner.frozen = true;
    auto l = make_runner("learner", learner, rig.cage.learner());
    rig.scheduler.attach(BoardId::kLearner, l);
    const RunResult result = rig.scheduler.run_until(kSecond);
    ASSERT_EQ(result.reason, StopReason::kStalled);
    EXPECT_EQ(result.board, BoardId::kLearner);
    EXPECT_EQ(result.time, 30 * kMillisecond);
    EXPECT_GT(learner.passes(), 0u);
}

TEST(Scheduler, AHandlerThatNeverClearsItsRequestIsReportedNotLooped) {
    Rig rig;
    ScriptedImage force_io(rig.cage.force_io());
    force_io.on_start = [](hal::ProcessorPlatform& p) {
        auto& platform = static_cast<hal::ForceIoPlatform&>(p);
        return platform.jr3_port.on_word([](void*) {}, nullptr);  // never takes the word
    };
    auto f = make_runner("force_io", force_io, rig.cage.force_io());
    rig.scheduler.attach(BoardId::kForceIo, f);
    const RunResult result = rig.scheduler.run_until(kSecond);
    ASSERT_EQ(result.reason, StopReason::kInterruptStorm);
    EXPECT_EQ(result.board, BoardId::kForceIo);
    EXPECT_NE(result.message.find("level 4"), std::string::npos) << result.message;
}

TEST(Scheduler, StopConditionEndsTheRunAtTheInstantItHolds) {
    Rig rig;
    DummyServo servo(rig.cage.servo());
    auto s = make_runner("servo", servo, rig.cage.servo());
    rig.scheduler.attach(BoardId::kServo, s);
    const RunResult result = rig.scheduler.run_until(
        kSecond, [](void* ctx) { return static_cast<DummyServo*>(ctx)->ticks() == 7; }, &servo);
    EXPECT_EQ(result.reason, StopReason::kCondition);
    EXPECT_EQ(result.time, 7 * kMillisecond);
    rig.scheduler.run_for(3 * kMillisecond);  // and continues from there
    EXPECT_EQ(servo.ticks(), 10u);
}

TEST(Scheduler, MaskedInterruptsWaitUntilTheMaskIsLowered) {
    Rig rig;
    ScriptedPair pair(rig, BoardId::kLearner, BoardId::kServo);
    ScriptedImage& learner = pair.first;
    ScriptedImage& servo = pair.second;
    std::uint32_t saved = 0;
    learner.on_background = [&saved](hal::ProcessorPlatform& p, std::uint64_t pass) {
        if (pass == 0) {
            saved = p.interrupts.disable();
        } else if (pass == 3) {
            p.interrupts.restore(saved);
        }
    };
    servo.on_background = [](hal::ProcessorPlatform& p, std::uint64_t pass) {
        if (pass == 1) {
            p.mailbox.ring(BoardId::kLearner);
        }
    };
    rig.scheduler.run_until(5 * kMillisecond);
    ASSERT_EQ(learner.doorbells(), 1u);
    EXPECT_EQ(learner.doorbell_times()[0], 3000u);  // the learner's fourth pass (1 ms period)
}

}  // namespace
}  // namespace mitpar::engine::test

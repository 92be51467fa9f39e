// Every fault has an effect an image can observe, at the sim time it was scheduled.
#include "host_sim/engine/faults.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>

#include "tests/host_sim/engine/dummy_images.hpp"
#include "tests/host_sim/engine/engine_fixture.hpp"

namespace mitpar::engine::test {
namespace {

using hal::BoardId;

// The servo board rings the learner on every background pass (every 250 us).
struct RingEveryPass : ::testing::Test {
    RingEveryPass() {
        sender.on_background = [](hal::ProcessorPlatform& p, std::uint64_t) {
            p.mailbox.ring(BoardId::kLearner);
        };
    }
    Rig rig;
    ScriptedPair pair{rig, BoardId::kServo, BoardId::kLearner};
    ScriptedImage& sender = pair.first;
    ScriptedImage& receiver = pair.second;
};

TEST_F(RingEveryPass, DroppedDoorbellsNeverReachTheHandler) {
    rig.scheduler.faults().drop_doorbells(kMillisecond, BoardId::kLearner, 3);
    rig.scheduler.run_until(2 * kMillisecond);
    EXPECT_EQ(sender.passes(), 9u);
    EXPECT_EQ(receiver.doorbells(), 6u);
    EXPECT_EQ(rig.cage.doorbell_gate(BoardId::kLearner).dropped(), 3u);
    // The three rings of 1.00, 1.25 and 1.50 ms are the ones lost.
    EXPECT_EQ(receiver.doorbell_times()[4], 1750u);
}

TEST_F(RingEveryPass, RandomDropsFollowTheProbabilityAndTheSeed) {
    rig.scheduler.faults().drop_doorbells_randomly(0, BoardId::kLearner, 0.5);
    rig.scheduler.faults().restore_doorbells(500 * kMillisecond, BoardId::kLearner);
    rig.scheduler.run_until(600 * kMillisecond);
    const std::uint64_t dropped = rig.cage.doorbell_gate(BoardId::kLearner).dropped();
    EXPECT_GT(dropped, 800u);  // of 2000 rings in the first 500 ms
    EXPECT_LT(dropped, 1200u);
    EXPECT_EQ(receiver.doorbells() + dropped, sender.passes());
}

TEST(Faults, CorruptionFlipsOneBitOfTheNextWriteIntoTheRange) {
    Rig rig;
    ScriptedPair pair(rig, BoardId::kServo, BoardId::kLearner);
    ScriptedImage& writer = pair.first;
    ScriptedImage& reader = pair.second;
    std::uint32_t read_back = 0;
    writer.on_background = [](hal::ProcessorPlatform& p, std::uint64_t pass) {
        if (pass == 8 || pass == 12) {  // 2 ms, 3 ms
            p.peer_dpram[hal::index_of(BoardId::kLearner)].store(
                20 + static_cast<std::size_t>(pass), 0x12345678);
        }
    };
    reader.on_background = [&read_back](hal::ProcessorPlatform& p, std::uint64_t) {
        read_back = p.own_dpram.load(28);
    };
    rig.scheduler.faults().corrupt_next_write(kMillisecond,
                                              rig.cage.dpram(BoardId::kLearner).window(), 16, 16);
    rig.scheduler.run_until(4 * kMillisecond);
    ASSERT_EQ(rig.scheduler.faults().corruptions().size(), 1u);
    const Corruption& c = rig.scheduler.faults().corruptions()[0];
    EXPECT_EQ(c.time, 2 * kMillisecond);
    EXPECT_EQ(c.word, 28u);
    EXPECT_EQ(std::popcount(read_back ^ 0x12345678u), 1);
    EXPECT_EQ(rig.cage.learner().own_dpram.load(32), 0x12345678u);  // only the next write
}

TEST(Faults, CorruptionRangeOutsideTheWindowIsRefused) {
    Rig rig;
    EXPECT_THROW(rig.scheduler.faults().corrupt_next_write(
                     0, rig.cage.dpram(BoardId::kServo).window(), 16383, 2),
                 std::out_of_range);
}

TEST(Faults, StalledImageGetsNoTicksUntilResumed) {
    Rig rig;
    DummyServo servo(rig.cage.servo());
    auto s = make_runner("servo", servo, rig.cage.servo());
    rig.scheduler.attach(BoardId::kServo, s);
    rig.scheduler.faults().stall_image(10 * kMillisecond + 1, BoardId::kServo);
    rig.scheduler.faults().resume_image(40 * kMillisecond + 1, BoardId::kServo);
    rig.scheduler.run_until(40 * kMillisecond);
    EXPECT_EQ(servo.ticks(), 10u);
    EXPECT_TRUE(rig.scheduler.stalled(BoardId::kServo));
    rig.scheduler.run_until(45 * kMillisecond);
    // The request left up during the stall is taken at once, then the period resumes.
    EXPECT_EQ(servo.ticks(), 16u);
}

TEST(Faults, FrozenEncoderStopsFollowingThePlant) {
    Rig rig;
    DummyServo servo(rig.cage.servo());
    servo.drive(2, 4000);  // Z
    auto s = make_runner("servo", servo, rig.cage.servo());
    rig.scheduler.attach(BoardId::kServo, s);
    rig.scheduler.faults().freeze_encoder(10 * kMillisecond, 2);
    rig.scheduler.run_until(10 * kMillisecond);
    const std::int32_t at_freeze = servo.counts(2);
    EXPECT_NE(at_freeze, 0);
    rig.scheduler.run_until(300 * kMillisecond);
    EXPECT_EQ(servo.counts(2), at_freeze);
    EXPECT_EQ(rig.cage.whedco(1).counter(0), at_freeze);
    // The servo, blind, keeps pushing: the axis runs on past its target.
    EXPECT_GT(rig.cage.plant().encoder_counts(hal::Axis::kZ), 4000 + 1000);
}

struct Jr3Rig : ::testing::Test {
    Jr3Rig() { rig.scheduler.attach(BoardId::kForceIo, runner); }
    Rig rig;
    DummyForceIo force_io{rig.cage.force_io()};
    ImageAdapter<DummyForceIo> runner = make_runner("force_io", force_io, rig.cage.force_io());
};

TEST_F(Jr3Rig, SamplesArriveWordByWordThroughThePort) {
    rig.scheduler.run_until(100 * kMillisecond);
    EXPECT_GE(force_io.samples(), 98u);
    EXPECT_EQ(force_io.bad_samples(), 0u);
    EXPECT_EQ(rig.cage.jr3_words_lost(), 0u);
    EXPECT_EQ(force_io.last_sample().saturated, 0);
}

TEST_F(Jr3Rig, SaturatedChannelReadsFullScale) {
    rig.scheduler.faults().saturate_jr3(50 * kMillisecond, 2);
    rig.scheduler.run_until(49 * kMillisecond);  // the last scan before the fault
    EXPECT_NE(force_io.last_sample().counts[2], plant::kJr3CountMax);
    rig.scheduler.run_until(60 * kMillisecond);
    EXPECT_EQ(force_io.last_sample().counts[2], plant::kJr3CountMax);
    EXPECT_EQ(force_io.last_sample().saturated, 1u << 2);
    rig.scheduler.faults().clear_jr3_saturation(70 * kMillisecond);
    rig.scheduler.run_until(80 * kMillisecond);
    EXPECT_EQ(force_io.last_sample().saturated, 0);
}

TEST_F(Jr3Rig, JammedPegReadsFullScaleWhileZMovesUntilItsHoleIsTakenAway) {
    DummyServo servo(rig.cage.servo());
    auto servo_runner = make_runner("servo", servo, rig.cage.servo());
    rig.scheduler.attach(BoardId::kServo, servo_runner);
    // Two holes jam: the one in place, then the next one presented.
    rig.scheduler.faults().jam_peg(20 * kMillisecond, 2);
    rig.scheduler.run_until(30 * kMillisecond);
    EXPECT_EQ(force_io.last_sample().saturated, 0);  // Z at rest: the jam does not show
    servo.drive(2, 40000);                           // Z up
    rig.scheduler.run_until(60 * kMillisecond);
    ASSERT_GT(std::fabs(rig.cage.plant().axis(hal::Axis::kZ).velocity()),
              engine::CageModel::kJamSpeed);
    EXPECT_EQ(force_io.last_sample().saturated, 1u << 2);  // Fz
    rig.cage.plant().remove_hole();
    rig.scheduler.run_until(70 * kMillisecond);
    EXPECT_EQ(force_io.last_sample().saturated, 0);
    EXPECT_EQ(rig.cage.jammed_holes(), 1u);
    rig.cage.plant().present_hole(0.0, 0.0);
    rig.scheduler.run_until(80 * kMillisecond);
    EXPECT_EQ(force_io.last_sample().saturated, 1u << 2);
    rig.cage.plant().remove_hole();
    rig.scheduler.run_until(90 * kMillisecond);
    rig.cage.plant().present_hole(0.0, 0.0);
    rig.scheduler.run_until(100 * kMillisecond);
    EXPECT_EQ(force_io.last_sample().saturated, 0);  // both jams went with their holes
    EXPECT_EQ(rig.cage.jammed_holes(), 0u);
}

TEST_F(Jr3Rig, DisconnectedSensorSendsNoMoreWords) {
    rig.scheduler.faults().disconnect_jr3(50 * kMillisecond);
    rig.scheduler.faults().reconnect_jr3(90 * kMillisecond);
    rig.scheduler.run_until(52 * kMillisecond);
    const std::uint64_t words = force_io.words();
    rig.scheduler.run_until(90 * kMillisecond - 1);
    EXPECT_EQ(force_io.words(), words);
    rig.scheduler.run_until(100 * kMillisecond);
    EXPECT_GT(force_io.words(), words);
}

}  // namespace
}  // namespace mitpar::engine::test

// Same seed -> the same run, byte for byte; another seed -> another run.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/host_sim/engine/dummy_images.hpp"
#include "tests/host_sim/engine/engine_fixture.hpp"

namespace mitpar::engine::test {
namespace {

using hal::BoardId;

struct Outcome {
    std::uint64_t hash;
    std::vector<TraceEvent> events;
    std::string console;
    std::uint64_t samples_digest;
};

// All three boards busy: servo loop, JR3 stream, messages with random doorbell loss.
Outcome run(std::uint64_t seed) {
    SchedulerConfig config;
    config.keep_trace_events = true;
    Rig rig(seed, config);
    DummyServo servo(rig.cage.servo());
    servo.drive(0, 1500);
    servo.drive(5, -800);
    DummyForceIo force_io(rig.cage.force_io());
    ScriptedImage learner(rig.cage.learner());
    learner.on_background = [](hal::ProcessorPlatform& p, std::uint64_t pass) {
        p.peer_dpram[hal::index_of(BoardId::kServo)].store(0, static_cast<std::uint32_t>(pass));
        p.mailbox.ring(BoardId::kServo);
        if (pass % 50 == 0) {
            p.console.write("pass\n", 5);
        }
    };
    auto s = make_runner("servo", servo, rig.cage.servo());
    auto f = make_runner("force_io", force_io, rig.cage.force_io());
    auto l = make_runner("learner", learner, rig.cage.learner());
    rig.scheduler.attach(BoardId::kServo, s);
    rig.scheduler.attach(BoardId::kForceIo, f);
    rig.scheduler.attach(BoardId::kLearner, l);
    rig.scheduler.faults().drop_doorbells_randomly(10 * kMillisecond, BoardId::kServo, 0.3);
    rig.scheduler.faults().corrupt_next_write(50 * kMillisecond,
                                              rig.cage.dpram(BoardId::kServo).window(), 0, 1);
    rig.scheduler.run_until(300 * kMillisecond);
    return {rig.scheduler.trace().hash(), rig.scheduler.trace().events(),
            rig.cage.console(BoardId::kLearner).transmitted(), force_io.sample_digest()};
}

TEST(Determinism, SameSeedGivesAnIdenticalTrace) {
    const Outcome first = run(7);
    const Outcome second = run(7);
    EXPECT_GT(first.events.size(), 1000u);
    EXPECT_EQ(first.hash, second.hash);
    EXPECT_EQ(first.events, second.events);
    EXPECT_EQ(first.console, second.console);
    EXPECT_EQ(first.samples_digest, second.samples_digest);
}

TEST(Determinism, AnotherSeedGivesAnotherTrace) {
    const Outcome first = run(7);
    const Outcome other = run(8);
    EXPECT_NE(first.hash, other.hash);
    EXPECT_NE(first.samples_digest, other.samples_digest);  // JR3 noise follows the seed
}

}  // namespace
}  // namespace mitpar::engine::test

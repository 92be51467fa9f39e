// Simulated seconds per wall second: the whole cage with dummy images (servo tick 1 kHz
// reading six encoders and writing six DACs, the plant at 1 kHz, the JR3 stream word by
// word through the port interrupt, three background loops), beside the plant alone.
// Reported side by side; never asserted.
#include <benchmark/benchmark.h>

#include "host_sim/engine/cage_model.hpp"
#include "host_sim/engine/scheduler.hpp"
#include "host_sim/plant/plant.hpp"
#include "host_sim/plant/presets.hpp"
#include "tests/host_sim/engine/dummy_images.hpp"

namespace mitpar::engine {
namespace {

constexpr SimTime kChunk = 100 * kMillisecond;

void report(benchmark::State& state, double sim_seconds) {
    state.counters["sim_s_per_wall_s"] =
        benchmark::Counter(sim_seconds, benchmark::Counter::kIsRate);
}

struct Images {
    explicit Images(CageModel& cage)
        : servo(cage.servo()), force_io(cage.force_io()), learner(cage.learner()) {
        servo.drive(0, 1500);
        servo.drive(2, -2000);
        learner.on_background = [](hal::ProcessorPlatform& p, std::uint64_t pass) {
            p.peer_dpram[hal::index_of(hal::BoardId::kServo)].store(
                0, static_cast<std::uint32_t>(pass));
        };
    }
    test::DummyServo servo;
    test::DummyForceIo force_io;
    test::ScriptedImage learner;
};

void BM_CageWithDummyImages(benchmark::State& state) {
    SchedulerConfig config;
    const SimTime background = static_cast<SimTime>(state.range(0)) * kMicrosecond;
    for (SimTime& period : config.background_period) {
        period = background;
    }
    CageModel cage(plant::preset("coke_can"), 1);
    Scheduler scheduler(cage, config);
    Images images(cage);
    auto s = make_runner("servo", images.servo, cage.servo());
    auto f = make_runner("force_io", images.force_io, cage.force_io());
    auto l = make_runner("learner", images.learner, cage.learner());
    scheduler.attach(hal::BoardId::kServo, s);
    scheduler.attach(hal::BoardId::kForceIo, f);
    scheduler.attach(hal::BoardId::kLearner, l);
    double simulated = 0;
    for (auto _ : state) {
        const RunResult result = scheduler.run_for(kChunk);
        if (result.reason != StopReason::kTimeLimit) {
            state.SkipWithError(result.message.c_str());
            break;
        }
        simulated += static_cast<double>(kChunk) / kSecond;
    }
    report(state, simulated);
    state.counters["events_per_sim_s"] =
        static_cast<double>(scheduler.trace().count()) / (simulated > 0 ? simulated : 1);
}
BENCHMARK(BM_CageWithDummyImages)->Arg(250)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_PlantAlone(benchmark::State& state) {
    plant::Plant plant(plant::preset("coke_can"), 1);
    plant.set_dac_volts(hal::Axis::kX, 0.5);
    double simulated = 0;
    for (auto _ : state) {
        for (SimTime t = 0; t < kChunk; t += kMillisecond) {
            plant.step(1e-3);
        }
        simulated += static_cast<double>(kChunk) / kSecond;
    }
    report(state, simulated);
}
BENCHMARK(BM_PlantAlone)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mitpar::engine

BENCHMARK_MAIN();

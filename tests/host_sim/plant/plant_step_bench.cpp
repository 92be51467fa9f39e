// Plant steps per second (contact + six axes + JR3) and how the cost scales with the number
// of contact evaluations per step. Reported side by side; never asserted.
#include <benchmark/benchmark.h>

#include <cmath>

#include "host_sim/plant/plant.hpp"
#include "host_sim/plant/presets.hpp"

namespace mitpar::plant {
namespace {

// Free space: one contact evaluation per step (the fast path).
void BM_StepFree(benchmark::State& state) {
    Plant plant(preset("coke_can"), 1);
    for (unsigned a = 0; a < hal::kAxisCount; ++a) {
        plant.set_dac_volts(static_cast<hal::Axis>(a), 0.1);
    }
    long evals = 0;
    for (auto _ : state) {
        evals += plant.step(1e-3).contact_evaluations;
    }
    state.counters["steps/s"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
    state.counters["evals/step"] = static_cast<double>(evals) / state.iterations();
}
BENCHMARK(BM_StepFree);

// Sliding in contact with the gripper moving `range(0)` microinches per step: bigger moves
// need more Newton iterations, so evals/step grows with the argument.
void BM_StepSliding(benchmark::State& state) {
    Plant plant(preset("coke_can"), 1);
    plant.set_hole_error(0.0349, 0.0);  // 2°
    const double dz = 1e-6 * static_cast<double>(state.range(0));
    double z = -1.2;
    long evals = 0;
    long steps = 0;
    for (auto _ : state) {
        z -= dz;
        if (z < -1.8) {
            state.PauseTiming();
            z = -1.2;
            plant.axis(hal::Axis::kZ).set_position(0.0);
            plant.set_hole_error(0.0349, 0.0);
            state.ResumeTiming();
        }
        plant.axis(hal::Axis::kZ).set_position(z);
        evals += plant.step(1e-3).contact_evaluations;
        ++steps;
    }
    state.counters["steps/s"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
    state.counters["evals/step"] = static_cast<double>(evals) / static_cast<double>(steps);
}
BENCHMARK(BM_StepSliding)->Arg(1)->Arg(10)->Arg(100)->Arg(1000);

}  // namespace
}  // namespace mitpar::plant

BENCHMARK_MAIN();

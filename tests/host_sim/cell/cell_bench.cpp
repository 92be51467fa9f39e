// The firmware cell in simulated seconds per wall second: idle (boards booted, no
// series), and during a series. Ratios side by side in one run; nothing asserted.
#include <benchmark/benchmark.h>

#include "host_sim/cell/cell.hpp"
#include "host_sim/cell/native_engine.hpp"
#include "host_sim/plant/presets.hpp"

namespace mitpar::cell {
namespace {

CellConfig bench_config(engine::SimTime background = 250 * engine::kMicrosecond) {
    CellConfig c;
    c.plant = plant::preset("coke_can");
    engine::SchedulerConfig scheduler;
    scheduler.background_period[0] = background;
    scheduler.background_period[1] = background;
    c.engine = native_engine(scheduler);
    return c;
}

void report(benchmark::State& state, engine::SimTime sim) {
    state.counters["sim_s_per_wall_s"] =
        benchmark::Counter(static_cast<double>(sim) / engine::kSecond, benchmark::Counter::kIsRate);
}

void BM_CellIdle(benchmark::State& state) {
    Cell cell(bench_config(static_cast<engine::SimTime>(state.range(0)) * engine::kMicrosecond));
    engine::SimTime sim = 0;
    for (auto _ : state) {
        cell.run_until(cell.now() + engine::kSecond);
        sim += engine::kSecond;
    }
    report(state, sim);
}
BENCHMARK(BM_CellIdle)->Arg(250)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_CellSeries(benchmark::State& state) {
    Cell cell(bench_config());
    cell.command(hal::BoardId::kLearner, "start 10000");
    engine::SimTime sim = 0;
    for (auto _ : state) {
        cell.run_until(cell.now() + engine::kSecond);
        sim += engine::kSecond;
    }
    report(state, sim);
}
BENCHMARK(BM_CellSeries)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mitpar::cell

BENCHMARK_MAIN();

// The cost of one six-axis servo tick with fake HAL devices, through the HAL
// interfaces (virtual calls, as the firmware runs it) and with the device calls
// devirtualised (the controller instantiated on the final fake types), side by side,
// so "measure before adding virtual dispatch on the servo tick path" has a number.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "firmware/servo/servo_controller.hpp"
#include "firmware/servo/servo_controller_impl.hpp"
#include "tests/firmware/servo/fake_servo_hal.hpp"
#include "tests/firmware/servo/servo_rig.hpp"

namespace mitpar::firmware::servo::testing {
namespace {

using DirectServoController = BasicServoController<FakeEncoderBank, FakeDac, FakeDigitalIo>;

// Holds every axis at rest while its encoder dithers by one count, so the estimator,
// the PD laws and the DAC writes all do real work and nothing trips.
template <class Controller, class Encoders, class Dac>
void run_ticks(benchmark::State& state) {
    const std::uint32_t stamp = 0;
    FakeEncoderBank encoders(10);
    FakeDac dt1401(2, stamp);
    FakeDac dt1406(8, stamp);
    FakeDigitalIo dio(stamp);
    for (FakeDac* dac : {&dt1401, &dt1406}) {
        dac->record = false;
    }
    dio.record = false;
    const ServoConfig config = default_servo_config();
    Controller controller(config, {dio, rig_wiring<Encoders, Dac>(encoders, dt1401, dt1406)});
    if (controller.init() != hal::Status::kOk || controller.enable(0) != hal::Status::kOk) {
        state.SkipWithError("servo did not start");
        return;
    }
    hal::Microseconds now = 0;
    std::uint32_t k = 0;
    for (auto _ : state) {
        ++k;
        now += config.tick_period_us;
        for (unsigned ch = 0; ch < kAxisCount; ++ch) {
            encoders.preset(ch, static_cast<std::int32_t>(k & 1u));
        }
        controller.note_heartbeat(k, now);
        controller.tick(now);
        benchmark::ClobberMemory();
    }
    if (controller.state() != ServoState::kRunning) {
        state.SkipWithError("servo tripped during the benchmark");
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_ServoTickVirtual(benchmark::State& state) {
    run_ticks<ServoController, hal::EncoderBank, hal::AnalogOutput>(state);
}
BENCHMARK(BM_ServoTickVirtual);

void BM_ServoTickDevirtualised(benchmark::State& state) {
    run_ticks<DirectServoController, FakeEncoderBank, FakeDac>(state);
}
BENCHMARK(BM_ServoTickDevirtualised);

// The console report, then the ratio of the two (medians when repeated).
class RatioReporter : public benchmark::ConsoleReporter {
  public:
    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const Run& run : runs) {
            const std::string& name = run.run_name.function_name;
            if (run.error_occurred) {
                continue;
            }
            if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median") {
                ns_[name] = run.GetAdjustedRealTime();
                median_[name] = true;
            } else if (run.run_type == Run::RT_Iteration && !median_[name]) {
                ns_[name] = run.GetAdjustedRealTime();
            }
        }
    }
    void Finalize() override {
        ConsoleReporter::Finalize();
        const auto v = ns_.find("BM_ServoTickVirtual");
        const auto d = ns_.find("BM_ServoTickDevirtualised");
        if (v != ns_.end() && d != ns_.end() && d->second > 0.0) {
            std::printf(
                "six-axis tick: virtual HAL calls %.1f ns, devirtualised %.1f ns, "
                "ratio %.2f\n",
                v->second, d->second, v->second / d->second);
        }
    }

  private:
    std::map<std::string, double> ns_;
    std::map<std::string, bool> median_;
};

}  // namespace
}  // namespace mitpar::firmware::servo::testing

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    mitpar::firmware::servo::testing::RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    return 0;
}

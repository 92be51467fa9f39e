// Simulated milliseconds per wall second of the emulated cage: the three product images of
// the board build (./mitpar firmware) booted together, then run in chunks; the first chunk
// covers their boot, the later ones the steady state (amplifiers on from about 240 ms);
// fifty chunks, five simulated seconds.
// Reported, never asserted. Counters: the guest's MIPS (instructions of all three CPUs per
// wall second) and the block starts per wall second (the hot path's unit of work).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "host_sim/emulated/emulated_cage.hpp"
#include "host_sim/plant/presets.hpp"

namespace mitpar::emulated {
namespace {

using hal::BoardId;

constexpr engine::SimTime kChunk = 100 * engine::kMillisecond;
using hal::kBoards;

std::string image_path(const char* name) {
    return (std::filesystem::path(MITPAR_M68K_BUILD_DIR) / "firmware" /
            (std::string(name) + ".srec"))
        .string();
}

void BM_EmulatedCageThreeImages(benchmark::State& state) {
    if (!std::filesystem::exists(image_path("servo"))) {
        state.SkipWithError("the m68k images are missing: ./mitpar firmware");
        return;
    }
    EmulatedCage cell(plant::preset("coke_can"), 1);
    cell.boot(BoardId::kServo, image_path("servo"));
    cell.boot(BoardId::kForceIo, image_path("force_io"));
    cell.boot(BoardId::kLearner, image_path("learner"));
    std::uint64_t instructions_before = 0;
    std::uint64_t blocks_before = 0;
    for (const BoardId board : kBoards) {
        instructions_before += cell.cpu(board).stats().instructions;
        blocks_before += cell.cpu(board).stats().blocks;
    }
    for (auto _ : state) {
        cell.run_for(kChunk);
    }
    std::uint64_t instructions = 0;
    std::uint64_t blocks = 0;
    for (const BoardId board : kBoards) {
        instructions += cell.cpu(board).stats().instructions;
        blocks += cell.cpu(board).stats().blocks;
    }
    const double sim_ms = static_cast<double>(state.iterations()) * kChunk / engine::kMillisecond;
    state.counters["sim_ms_per_wall_s"] = benchmark::Counter(sim_ms, benchmark::Counter::kIsRate);
    state.counters["guest_MIPS"] = benchmark::Counter(
        static_cast<double>(instructions - instructions_before) / 1e6, benchmark::Counter::kIsRate);
    state.counters["blocks_per_s"] = benchmark::Counter(static_cast<double>(blocks - blocks_before),
                                                        benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EmulatedCageThreeImages)->Unit(benchmark::kMillisecond)->Iterations(50);

}  // namespace
}  // namespace mitpar::emulated

BENCHMARK_MAIN();

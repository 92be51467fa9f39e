// The cross-built images do the job: a short basic series on the emulated engine, as
// `mitpar-sim run --engine emulated` runs it, completes, writes every board's console
// and the images' timing, and gives the same bytes for the same seed. Built and run
// optimised (the `system` label): under the sanitizers the emulated CPUs run at a few
// times real time.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "host_sim/cell/emulated_engine.hpp"
#include "tests/host_sim/cell/series_run.hpp"
#include "tests/host_sim/emulated/product_images.hpp"

namespace mitpar::cell {
namespace {

namespace images = emulated::testing;
using series_run::basic_plan;
using series_run::run_to;
using series_run::SeriesRun;
using series_run::slurp;

TEST(EmulatedSystem, ThreeBasicAssembliesOnTheCrossBuiltImages) {
    ASSERT_TRUE(images::images_built());
    const SeriesRun run =
        run_to(basic_plan(3, 1, 0), "emulated", emulated_engine(images::image_dir()));
    ASSERT_TRUE(run.outcome.completed) << run.outcome.error;
    EXPECT_EQ(run.summary.assemblies, 3u);
    for (const char* board : {"servo", "force_io", "learner"}) {
        const std::string console = slurp(run.dir / "consoles" / (std::string(board) + ".log"));
        EXPECT_NE(console.find(std::string("MITPAR ") + board + " image "), std::string::npos)
            << board;
    }
    const auto timing = nlohmann::json::parse(slurp(run.dir / "timing.json"));
    EXPECT_EQ(timing["images"].size(), 3u);
    std::printf(
        "emulated basic, 3 assemblies: %.1f s simulated; servo tick max %.3f of its "
        "period (worst case %.3f)\n",
        static_cast<double>(run.outcome.sim_time_us) * 1e-6,
        timing["servo_tick_max_share_of_period"]["cache_case"].get<double>(),
        timing["servo_tick_max_share_of_period"]["worst_case"].get<double>());
}

TEST(EmulatedSystem, TheSameSeedGivesTheSameBytes) {
    ASSERT_TRUE(images::images_built());
    const SeriesRun first =
        run_to(basic_plan(1, 5, 0), "emulated_a", emulated_engine(images::image_dir()));
    const SeriesRun second =
        run_to(basic_plan(1, 5, 0), "emulated_b", emulated_engine(images::image_dir()));
    ASSERT_TRUE(first.outcome.completed) << first.outcome.error;
    for (const char* file : series_run::kFiles) {
        EXPECT_EQ(slurp(first.dir / file), slurp(second.dir / file)) << file;
    }
    EXPECT_EQ(slurp(first.dir / "timing.json"), slurp(second.dir / "timing.json"));
    EXPECT_EQ(slurp(first.dir / "consoles" / "learner.log"),
              slurp(second.dir / "consoles" / "learner.log"));
}

}  // namespace
}  // namespace mitpar::cell

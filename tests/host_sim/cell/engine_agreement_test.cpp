// The two engines agree: the same sources, compiled for the host or cross-built for the
// 68020 and run on the emulated boards, differ only in arithmetic and timing, so over the
// basic experiment's seeds 1-3 x 40 assemblies the success rate agrees within 0.05 and
// the mean PI1 of the 20-assembly windows within 0.1. Built and run optimised (label
// agreement): the emulated series take a few minutes.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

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

constexpr std::uint32_t kAssemblies = 40;
constexpr std::uint64_t kSeeds[] = {1, 2, 3};

struct Figures {
    double success_rate = 0.0;
    double mean_pi1 = 0.0;
};

Figures figures_of(const std::vector<SeriesRun>& runs) {
    Figures f;
    std::size_t windows = 0;
    for (const SeriesRun& run : runs) {
        f.success_rate += run.summary.success_rate.value_or(0.0) / runs.size();
        for (const double pi1 : series_run::pi1_column(slurp(run.dir / "assemblies.csv"))) {
            if (pi1 >= 0.0) {
                f.mean_pi1 += pi1;
                ++windows;
            }
        }
    }
    f.mean_pi1 = windows == 0 ? 0.0 : f.mean_pi1 / windows;
    return f;
}

TEST(EngineAgreement, BasicSeriesSucceedAndLearnAlikeOnBothEngines) {
    ASSERT_TRUE(images::images_built());
    std::vector<SeriesRun> native;
    std::vector<SeriesRun> emulated;
    for (const std::uint64_t seed : kSeeds) {
        const std::string name = "agreement_" + std::to_string(seed);
        native.push_back(run_to(basic_plan(kAssemblies, seed), name + "_native"));
        emulated.push_back(run_to(basic_plan(kAssemblies, seed), name + "_emulated",
                                  emulated_engine(images::image_dir())));
        ASSERT_TRUE(native.back().outcome.completed) << native.back().outcome.error;
        ASSERT_TRUE(emulated.back().outcome.completed) << emulated.back().outcome.error;
        std::printf(
            "seed %llu: success native %.3f emulated %.3f; mean PI1 native %.3f emulated "
            "%.3f\n",
            static_cast<unsigned long long>(seed), native.back().summary.success_rate.value_or(0.0),
            emulated.back().summary.success_rate.value_or(0.0),
            figures_of({native.back()}).mean_pi1, figures_of({emulated.back()}).mean_pi1);
    }
    const Figures n = figures_of(native);
    const Figures e = figures_of(emulated);
    std::printf(
        "seeds 1-3 x %u: success native %.3f emulated %.3f; mean PI1 native %.3f "
        "emulated %.3f\n",
        kAssemblies, n.success_rate, e.success_rate, n.mean_pi1, e.mean_pi1);
    EXPECT_NEAR(e.success_rate, n.success_rate, 0.05);
    EXPECT_NEAR(e.mean_pi1, n.mean_pi1, 0.1);
}

}  // namespace
}  // namespace mitpar::cell

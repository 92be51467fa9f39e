// The sweep's PI1 plots: one per experiment and override with every seed, and the bands.
#include "host_sim/sweep/sweep_plots.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "host_sim/series/gnuplot.hpp"
#include "tests/host_sim/sweep/hand_made_sweep.hpp"

namespace mitpar::sweep {
namespace {

namespace fs = std::filesystem;

TEST(SweepPlots, SeedsAndBandsPerGroup) {
    if (!series::gnuplot_available()) {
        GTEST_SKIP() << "gnuplot is not installed";
    }
    const fs::path dir = testing::fresh_dir("plots");
    testing::write_finished_series(dir, testing::point("basic", 1), {}, {0.5, 0.75, std::nullopt});
    testing::write_finished_series(dir, testing::point("basic", 2), {}, {0.25, 1.0});
    testing::write_finished_series(dir, testing::point("hysteresis", 1), {}, {0.5});
    const std::vector<fs::path> made = write_sweep_plots(read_sweep(dir), dir);
    EXPECT_EQ(made,
              (std::vector<fs::path>{dir / "pi1_seeds_basic.png", dir / "pi1_seeds_hysteresis.png",
                                     dir / "pi1_bands.png"}));
    const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    for (const fs::path& png : made) {
        std::ifstream in(png, std::ios::binary);
        unsigned char head[8] = {};
        in.read(reinterpret_cast<char*>(head), 8);
        EXPECT_EQ(std::memcmp(head, kPng, 8), 0) << png;
    }
    // basic: assembly 1 mean of 0.5 and 0.25, range 0.25-0.5; assembly 2 of 0.75 and 1.0.
    std::ifstream bands(dir / "pi1_bands.dat");
    std::string header, first, second;
    std::getline(bands, header);
    std::getline(bands, first);
    std::getline(bands, second);
    EXPECT_EQ(first, "1 0.375000 0.250000 0.500000");
    EXPECT_EQ(second, "2 0.875000 0.750000 1.000000");
    fs::remove_all(dir);
}

TEST(SweepPlots, NoWindowsNoPlots) {
    const fs::path dir = testing::fresh_dir("plots_none");
    testing::write_finished_series(dir, testing::point("basic", 1), {}, {std::nullopt});
    EXPECT_TRUE(write_sweep_plots(read_sweep(dir), dir).empty());
    EXPECT_FALSE(fs::exists(dir / "pi1_bands.png"));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace mitpar::sweep

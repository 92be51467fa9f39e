// gnuplot makes the three learning-curve PNGs (skipped only where gnuplot is absent).
#include "host_sim/series/plots.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <fstream>

#include "tests/host_sim/series/synthetic_series.hpp"

namespace mitpar::series {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("mitpar_plots_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

TEST(Plots, ThreePngFiles) {
    if (!gnuplot_available()) {
        GTEST_SKIP() << "gnuplot is not installed";
    }
    SeriesLog log;
    testing::feed_eighty(log);
    const fs::path dir = fresh_dir("png");
    const std::vector<fs::path> made = write_plots(log, dir);
    ASSERT_EQ(made.size(), 3u);
    const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    for (const char* name : kPlotFiles) {
        std::ifstream in(dir / name, std::ios::binary);
        ASSERT_TRUE(in) << name;
        unsigned char head[8] = {};
        in.read(reinterpret_cast<char*>(head), 8);
        EXPECT_EQ(std::memcmp(head, kPng, 8), 0) << name;
    }
    fs::remove_all(dir);
}

TEST(Plots, NoCompleteWindowNoPlots) {
    SeriesLog log;
    log.on_assembly(testing::finished(1, 1, 1, 1, 1), 0);
    const fs::path dir = fresh_dir("none");
    EXPECT_TRUE(write_plots(log, dir).empty());
    EXPECT_FALSE(fs::exists(dir / "pi1.png"));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace mitpar::series

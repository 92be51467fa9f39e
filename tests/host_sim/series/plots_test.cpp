// gnuplot makes the learning-curve PNGs (skipped only where gnuplot is absent), the visits axis
// and the baseline among them.
#include "host_sim/series/plots.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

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

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(Plots, FourPngFiles) {
    if (!gnuplot_available()) {
        GTEST_SKIP() << "gnuplot is not installed";
    }
    SeriesLog log;
    testing::feed_eighty(log);
    const fs::path dir = fresh_dir("png");
    const std::vector<fs::path> made = write_plots(log, dir, 10);
    ASSERT_EQ(made.size(), 4u);
    EXPECT_EQ(made.back(), dir / "learning_axes.png");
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

// The visits axis: each window's state visits before its first assembly (feed_eighty: 2 a
// piece up to 30, then 1, assembly 40 none), and the baseline's end on both axes.
TEST(Plots, TheVisitsAxisAndTheBaselineAreWritten) {
    if (!gnuplot_available()) {
        GTEST_SKIP() << "gnuplot is not installed";
    }
    SeriesLog log;
    testing::feed_eighty(log);
    const fs::path dir = fresh_dir("visits");
    write_plots(log, dir, 10);
    const std::string data = slurp(dir / "learning_curve.dat");
    EXPECT_NE(data.find("\n1 0.500000 0.500000 0\n"), std::string::npos) << data;
    EXPECT_NE(data.find("\n31 1.000000 0.000000 60\n"), std::string::npos) << data;
    EXPECT_NE(data.find("\n42 "), std::string::npos);
    EXPECT_NE(data.find(" 70\n43 "), std::string::npos) << data;
    const std::string script = slurp(dir / "plots.gnuplot");
    // Learning starts at assembly 11, after 20 visits.
    EXPECT_NE(script.find("set arrow from 11, graph 0 to 11, graph 1"), std::string::npos);
    EXPECT_NE(script.find("set arrow from 20, graph 0 to 20, graph 1"), std::string::npos);
    EXPECT_NE(script.find("using 4:2"), std::string::npos);
    EXPECT_NE(script.find("using 4:3"), std::string::npos);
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

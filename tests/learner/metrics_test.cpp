#include "learner/metrics.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace mitpar::learner {
namespace {

AssemblyMetrics assembly(std::uint32_t necessary, std::uint32_t made, std::uint32_t fresh,
                         std::uint32_t visited) {
    AssemblyMetrics m;
    m.necessary_x_moves = necessary;
    m.total_x_moves = made;
    m.new_states = fresh;
    m.states_visited = visited;
    m.branch_points = visited;
    m.outcome = Outcome::kSuccess;
    return m;
}

TEST(Metrics, WindowOfTwentyOverAScriptedSeries) {
    std::vector<AssemblyMetrics> series;
    for (std::uint32_t i = 0; i < 25; ++i) {
        series.push_back(assembly(10, 10 + i, i % 2, 2));
    }
    PerformanceWindow w;
    ASSERT_TRUE(performance_window(series, 0, &w));
    // necessary 20 * 10 = 200; made sum_{i<20} (10 + i) = 390; new 10; visited 40.
    EXPECT_DOUBLE_EQ(w.pi1, 200.0 / 390.0);
    EXPECT_DOUBLE_EQ(w.pi2, 10.0 / 40.0);
    EXPECT_EQ(w.first, 0u);
    EXPECT_EQ(w.last, 19u);
    ASSERT_TRUE(performance_window(series, 5, &w));
    EXPECT_DOUBLE_EQ(w.pi1, 200.0 / (200.0 + (5 + 24) * 20 / 2));
    EXPECT_FALSE(performance_window(series, 6, &w));  // only 19 left
}

TEST(Metrics, ZeroMoveAssembliesAreLeftOut) {
    std::vector<AssemblyMetrics> series;
    for (std::uint32_t i = 0; i < 20; ++i) {
        series.push_back(assembly(4, 8, 1, 1));
        if (i % 5 == 0) {
            series.push_back(AssemblyMetrics{});  // no branch point at all
            series.back().outcome = Outcome::kSuccess;
        }
    }
    ASSERT_EQ(series.size(), 24u);
    EXPECT_EQ(learning_assemblies(series), 20u);
    PerformanceWindow w;
    ASSERT_TRUE(performance_window(series, 0, &w));
    EXPECT_EQ(w.first, 0u);
    EXPECT_EQ(w.last, 23u);  // the window spans the 4 zero-move ones
    EXPECT_DOUBLE_EQ(w.pi1, 0.5);
    EXPECT_DOUBLE_EQ(w.pi2, 1.0);
    EXPECT_FALSE(performance_window(series, 1, &w));
}

TEST(Metrics, EmptySumsAreNotValid) {
    std::vector<AssemblyMetrics> series(3, assembly(0, 0, 0, 1));
    PerformanceWindow w;
    ASSERT_TRUE(performance_window(series, 0, &w, 3));
    EXPECT_FALSE(w.pi1_valid);
    EXPECT_TRUE(w.pi2_valid);
    EXPECT_DOUBLE_EQ(w.pi2, 0.0);
}

}  // namespace
}  // namespace mitpar::learner

// A series of assemblies against a toy plant: the driver, backtracking and metrics
// together, as the learner board will run them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "learner/backtracking.hpp"
#include "learner/move_driver.hpp"
#include "learner/table_text_format.hpp"

namespace mitpar::learner {
namespace {

// A hole centred at X = goal whose mouth is at Z = 0.5 and bottom at Z = 0: the side force
// grows with the X error and the depth, Fθ follows it, the bottom pushes back in Z.
Measurement plant(const GripCommand& c, double goal) {
    const double depth = std::max(0.0, 0.5 - c.z);
    Measurement m;
    m.fx = 200.0 * (c.x - goal) * depth;
    m.ftheta = -0.5 * m.fx;
    m.fz = c.z < 0.001 ? 20.0 : 0.0;
    m.x = c.x;
    m.z = c.z;
    m.theta = c.theta;
    return m;
}

LearnerConfig series_config() {
    LearnerConfig c;
    c.increment_z = 0.1;
    c.force_limit = 2.0;
    c.ranges[static_cast<std::size_t>(StateQuantity::kFx)] = {-4.0, 4.0, 6};
    c.ranges[static_cast<std::size_t>(StateQuantity::kFtheta)] = {-2.0, 2.0, 6};
    c.ranges[static_cast<std::size_t>(StateQuantity::kDFxDz)] = {-60.0, 60.0, 6};
    c.ranges[static_cast<std::size_t>(StateQuantity::kDFthetaDz)] = {-30.0, 30.0, 6};
    c.ranges[static_cast<std::size_t>(StateQuantity::kZ)] = {0.0, 1.0, 6};
    return c;
}

struct Series {
    std::vector<AssemblyMetrics> metrics;
    std::string table;
};

Series run_series(std::uint64_t seed, int assemblies, bool bold_after = false) {
    auto table = std::make_unique<FixedStateTable<256>>();
    LearnerConfig config = series_config();
    Random errors(seed ^ 0xABCDu);
    Series s;
    for (int n = 0; n < assemblies; ++n) {
        config.bold_move = bold_after && n >= assemblies / 2;
        MoveDriver driver(config, *table, seed * 1000 + static_cast<std::uint64_t>(n));
        const double goal = errors.clipped_gaussian(0.08);
        GripCommand c{0.0, 1.0, 0.0};
        for (int step = 0; step < 2000 && !driver.done(); ++step) {
            c = driver.step(plant(c, goal)).command;
        }
        EXPECT_TRUE(driver.done());
        if (driver.record().metrics.outcome == Outcome::kSuccess) {
            EXPECT_NE(backtrack(driver.record(), *table).status, BacktrackStatus::kTableFull);
            // The peg ended over the hole: the net X moves made up the error.
            const double final_x = c.x;
            EXPECT_LT(std::fabs(final_x - goal), 0.03);
        }
        s.metrics.push_back(driver.record().metrics);
    }
    std::string dump(64 * 1024, '\0');
    dump.resize(dump_table_text(*table, dump.data(), dump.size()).bytes);
    s.table = dump;
    return s;
}

TEST(LearningSeries, LearnsToMakeFewerWrongMoves) {
    const Series s = run_series(1, 120);
    int successes = 0;
    for (const AssemblyMetrics& m : s.metrics) {
        successes += m.outcome == Outcome::kSuccess ? 1 : 0;
    }
    EXPECT_GE(successes, 114);
    const std::size_t counted = learning_assemblies(s.metrics);
    ASSERT_GE(counted, 60u);
    PerformanceWindow first, last;
    ASSERT_TRUE(performance_window(s.metrics, 0, &first));
    ASSERT_TRUE(performance_window(s.metrics, counted - kPerformanceWindow, &last));
    // §4.2: PI1 rises towards 1 as the moves become the necessary ones, PI2 falls as
    // fewer states are new.
    EXPECT_GT(last.pi1, first.pi1 + 0.1) << first.pi1 << " -> " << last.pi1;
    EXPECT_LT(last.pi2, first.pi2) << first.pi2 << " -> " << last.pi2;
}

TEST(LearningSeries, SameSeedSameSeries) {
    const Series a = run_series(3, 30);
    const Series b = run_series(3, 30);
    EXPECT_EQ(a.table, b.table);
    ASSERT_EQ(a.metrics.size(), b.metrics.size());
    for (std::size_t i = 0; i < a.metrics.size(); ++i) {
        EXPECT_EQ(a.metrics[i].total_x_moves, b.metrics[i].total_x_moves);
    }
    EXPECT_NE(a.table, run_series(4, 30).table);
}

}  // namespace
}  // namespace mitpar::learner

// SeriesLog and summarize() on the hand-made 80-assembly series (synthetic_series.hpp).
#include "host_sim/series/series_summary.hpp"

#include <gtest/gtest.h>

#include "tests/host_sim/series/synthetic_series.hpp"

namespace mitpar::series {
namespace {

using namespace testing;

class EightySeries : public ::testing::Test {
  protected:
    void SetUp() override { feed_eighty(log_); }
    SeriesLog log_;
};

TEST_F(EightySeries, KStartedAnnouncementsAreNotRows) {
    EXPECT_EQ(log_.finished(), 80u);
    const auto rows = log_.rows();
    ASSERT_EQ(rows.size(), 80u);
    EXPECT_EQ(rows[0].record.number, 1u);
    // No duration in the record: measured from its kStarted (10 s apart).
    EXPECT_EQ(rows[0].sim_duration_us, 10'000'000u);
}

TEST_F(EightySeries, WindowsLeaveZeroMoveAssembliesOut) {
    const auto rows = log_.rows();
    // Window at 1: counted 1..20, all 1/2 moves, 20 new of 40 visited.
    ASSERT_TRUE(rows[0].pi1 && rows[0].pi2);
    EXPECT_DOUBLE_EQ(*rows[0].pi1, 0.5);
    EXPECT_DOUBLE_EQ(*rows[0].pi2, 0.5);
    // Window at 29: counted 29..49 without 40 = 20 assemblies, two of 2 moves: 20/22.
    // Had assembly 40 taken a slot it would be 19/21.
    ASSERT_TRUE(rows[28].pi1 && rows[28].pi2);
    EXPECT_DOUBLE_EQ(*rows[28].pi1, 20.0 / 22.0);
    EXPECT_DOUBLE_EQ(*rows[28].pi2, 2.0 / 22.0);
    // The zero-move assembly has no window of its own.
    EXPECT_FALSE(rows[39].pi1);
    // 79 counted assemblies: the last window starts at counted 59, i.e. assembly 61.
    EXPECT_TRUE(rows[60].pi1);
    EXPECT_FALSE(rows[61].pi1);
    EXPECT_FALSE(rows[61].pi2);
}

TEST_F(EightySeries, SummaryFieldsByHand) {
    const SeriesSummary s = summarize(log_, 123'456'789, 2.0);
    EXPECT_EQ(s.assemblies, 80u);
    ASSERT_TRUE(s.success_rate);
    EXPECT_DOUBLE_EQ(*s.success_rate, 78.0 / 80.0);
    // Assemblies 51..80: 60 failed.
    ASSERT_TRUE(s.success_rate_after_50);
    EXPECT_DOUBLE_EQ(*s.success_rate_after_50, 29.0 / 30.0);
    // Window at 28 holds 28, 29, 30 (3 x 2 moves): 20/23 < 0.9; from 29 on every window
    // is 20/22 or 20/20 (the windows holding 70 have 3 moves once: 20/22).
    ASSERT_TRUE(s.converged_at);
    EXPECT_EQ(*s.converged_at, 29u);
    // Windows starting at 50..61: 50 alone misses 70 (1.0), 51..61 hold it (20/22).
    ASSERT_TRUE(s.pi1_after_50);
    EXPECT_NEAR(*s.pi1_after_50, (1.0 + 11.0 * 20.0 / 22.0) / 12.0, 1e-12);
    EXPECT_EQ(s.distinct_states, 5u);
    // 30 x 2 + 24 x 1 (31..55 without 40) + 24 x 2 + 3 (56..80, 70 has 3).
    EXPECT_EQ(s.state_visits, 135u);
    // States 1, 2, 3 first seen in assemblies 1..20; 4 at 25, 5 at 70.
    ASSERT_TRUE(s.states_first_seen_in_first_20);
    EXPECT_DOUBLE_EQ(*s.states_first_seen_in_first_20, 3.0 / 5.0);
    // Last 50 = 31..80: 0 (40), 24 ones, 24 twos, one 3: the middle pair is 1 and 2.
    ASSERT_TRUE(s.median_branch_points_last_50);
    EXPECT_DOUBLE_EQ(*s.median_branch_points_last_50, 1.5);
    EXPECT_DOUBLE_EQ(s.sim_seconds, 123.456789);
    ASSERT_TRUE(s.speedup);
    EXPECT_DOUBLE_EQ(*s.speedup, 123.456789 / 2.0);
}

TEST_F(EightySeries, SimSecondsFallBackToTheLogSpan) {
    // 80 assemblies 10 s apart, from the first kStarted at 0 to the last record at 800 s.
    EXPECT_DOUBLE_EQ(summarize(log_, 0, 0.0).sim_seconds, 800.0);
    EXPECT_FALSE(summarize(log_, 0, 0.0).speedup);
}

TEST(SeriesSummary, ConvergenceLostByALaterWindowIsNull) {
    SeriesLog log;
    // 30 good assemblies then 30 with 1 of 4 moves: the last windows are far below 0.9.
    for (std::uint32_t n = 1; n <= 60; ++n) {
        log.on_assembly(finished(n, 1, n <= 30 ? 1 : 4, 0, 1), 0);
    }
    const SeriesSummary s = summarize(log, 0, 0.0);
    EXPECT_FALSE(s.converged_at);
    EXPECT_FALSE(s.pi1_after_50);  // the windows start at 1..41
}

TEST(SeriesSummary, ShortSeriesHaveNullFields) {
    SeriesLog log;
    for (std::uint32_t n = 1; n <= 19; ++n) {
        log.on_assembly(finished(n, 1, 1, 1, 1), 0);
    }
    const SeriesSummary s = summarize(log, 0, 0.0);
    EXPECT_EQ(s.assemblies, 19u);
    EXPECT_FALSE(s.success_rate_after_50);
    EXPECT_FALSE(s.converged_at);  // no 20-assembly window
    EXPECT_FALSE(s.pi1_after_50);
    EXPECT_FALSE(s.states_first_seen_in_first_20);  // no branch point records
    ASSERT_TRUE(s.median_branch_points_last_50);
    EXPECT_DOUBLE_EQ(*s.median_branch_points_last_50, 1.0);
}

TEST(SeriesSummary, EmptySeries) {
    const SeriesSummary s = summarize(SeriesLog{}, 0, 0.0);
    EXPECT_EQ(s.assemblies, 0u);
    EXPECT_FALSE(s.success_rate);
    EXPECT_FALSE(s.median_branch_points_last_50);
}

}  // namespace
}  // namespace mitpar::series

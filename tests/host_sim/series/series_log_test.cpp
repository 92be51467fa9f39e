// SeriesLog handing its rows on as they become final: the same rows, branch points and
// summary as a log that keeps everything, while holding only the rows whose PI window is
// still open.
#include "host_sim/series/series_log.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "tests/host_sim/series/synthetic_series.hpp"

namespace mitpar::series {
namespace {

using namespace testing;

struct RecordingSink final : SeriesRowSink {
    void on_row(const AssemblyRow& row) override { rows.push_back(row); }
    void on_branch_point(const protocol::BranchPointRecord& point,
                         std::optional<protocol::AssemblyOutcome> outcome) override {
        points.push_back(point);
        outcomes.push_back(outcome);
    }
    std::vector<AssemblyRow> rows;
    std::vector<protocol::BranchPointRecord> points;
    std::vector<std::optional<protocol::AssemblyOutcome>> outcomes;
};

TEST(StreamingSeriesLog, HandsOnWhatAKeepingLogKeeps) {
    SeriesLog kept;
    feed_eighty(kept);
    RecordingSink sink;
    SeriesLog streamed(sink);
    feed_eighty(streamed);
    EXPECT_EQ(streamed.summary(0, 0.0).pi1_after_50, kept.summary(0, 0.0).pi1_after_50);
    streamed.finish();

    const std::vector<AssemblyRow> rows = kept.rows();
    ASSERT_EQ(sink.rows.size(), rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        EXPECT_EQ(sink.rows[i].record.number, rows[i].record.number) << i;
        EXPECT_EQ(sink.rows[i].sim_duration_us, rows[i].sim_duration_us) << i;
        EXPECT_EQ(sink.rows[i].pi1, rows[i].pi1) << i;
        EXPECT_EQ(sink.rows[i].pi2, rows[i].pi2) << i;
    }
    ASSERT_EQ(sink.points.size(), kept.branch_points().size());
    for (std::size_t i = 0; i < sink.points.size(); ++i) {
        EXPECT_EQ(sink.points[i].assembly, kept.branch_points()[i].assembly);
        EXPECT_EQ(sink.outcomes[i], kept.outcome_of(sink.points[i].assembly));
    }
    const SeriesSummary a = kept.summary(123, 1.0);
    const SeriesSummary b = streamed.summary(123, 1.0);
    EXPECT_EQ(a.assemblies, b.assemblies);
    EXPECT_EQ(a.success_rate, b.success_rate);
    EXPECT_EQ(a.success_rate_after_50, b.success_rate_after_50);
    EXPECT_EQ(a.converged_at, b.converged_at);
    EXPECT_EQ(a.pi1_after_50, b.pi1_after_50);
    EXPECT_EQ(a.distinct_states, b.distinct_states);
    EXPECT_EQ(a.state_visits, b.state_visits);
    EXPECT_EQ(a.states_first_seen_in_first_20, b.states_first_seen_in_first_20);
    EXPECT_EQ(a.median_branch_points_last_50, b.median_branch_points_last_50);
    // Nothing is kept: what was handed on is gone from the log.
    EXPECT_TRUE(streamed.branch_points().empty());
    EXPECT_TRUE(streamed.rows().empty());
}

TEST(StreamingSeriesLog, HoldsOnlyTheRowsOfTheOpenWindowHoweverLongTheSeries) {
    RecordingSink sink;
    SeriesLog log(sink);
    constexpr std::uint32_t kAssemblies = 5000;
    std::size_t most_held = 0;
    for (std::uint32_t n = 1; n <= kAssemblies; ++n) {
        log.on_assembly(started(n), 0);
        if (n % 4 == 0) {
            log.on_assembly(finished(n, 0, 0, 0, 0), 0);  // zero-move: no window of its own
        } else {
            log.on_assembly(finished(n, 1, 2, 0, 1), 0);
            log.on_branch_point(branch(n, 0, {static_cast<std::int32_t>(n % 7)}));
        }
        most_held = std::max(most_held, log.held_rows());
        // Every row but those of the last 20 counted (and the zero-move among them) is out.
        ASSERT_EQ(sink.rows.size() + log.held_rows(), n);
    }
    // 20 counted and the zero-move assemblies between them (one in four).
    EXPECT_LE(most_held, learner::kPerformanceWindow + learner::kPerformanceWindow / 3 + 1);
    EXPECT_EQ(log.finished(), kAssemblies);
    EXPECT_TRUE(log.branch_points().empty());
    EXPECT_EQ(log.summary(0, 0.0).distinct_states, 7u);
    log.finish();
    EXPECT_EQ(log.held_rows(), 0u);
    ASSERT_EQ(sink.rows.size(), kAssemblies);
    EXPECT_TRUE(sink.rows[kAssemblies - 30].pi1);  // a full window
    EXPECT_FALSE(sink.rows[kAssemblies - 2].pi1);  // fewer than 20 counted after it
}

}  // namespace
}  // namespace mitpar::series

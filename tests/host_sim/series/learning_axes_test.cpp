// The learning figures on the thesis' axes (learning_axes.hpp) for hand-made series whose
// answers are worked out here.
#include "host_sim/series/learning_axes.hpp"

#include <gtest/gtest.h>

#include "host_sim/series/experiments.hpp"
#include "tests/host_sim/series/synthetic_series.hpp"

namespace mitpar::series {
namespace {

using namespace testing;

class EightyAxes : public ::testing::Test {
  protected:
    void SetUp() override { feed_eighty(log_); }
    LearningAxes with_baseline(std::uint32_t baseline) const {
        return learning_axes(log_.rows(), log_.branch_points(), baseline);
    }
    SeriesLog log_;
};

TEST_F(EightyAxes, FirstLearningWindowAtOrAboveEachPi1) {
    // Assemblies 1..30 make 2 X moves for 1 necessary, later ones 1 (70: 3), 40 is
    // zero-move: the window at n <= 30 holds 31 - n of the 2-move ones, PI1 = 20 / (51 - n),
    // 0.8 first at n = 26 (20/25), 0.9 first at 29 (20/22). With a 10-assembly baseline
    // they are learning assemblies 16 and 19.
    const LearningAxes a = with_baseline(10);
    ASSERT_TRUE(a.learning_assemblies_to_pi1_0_8);
    ASSERT_TRUE(a.learning_assemblies_to_pi1_0_9);
    EXPECT_EQ(*a.learning_assemblies_to_pi1_0_8, 16u);
    EXPECT_EQ(*a.learning_assemblies_to_pi1_0_9, 19u);
    // A baseline of 27 leaves the 0.8 window at 26 out: learning starts at 28 (20/23 =
    // 0.87), learning assembly 1; 0.9 at 29, learning assembly 2.
    const LearningAxes late = with_baseline(27);
    EXPECT_EQ(late.learning_assemblies_to_pi1_0_8, 1u);
    EXPECT_EQ(late.learning_assemblies_to_pi1_0_9, 2u);
}

TEST_F(EightyAxes, NoWindowAtThePi1IsNull) {
    // Past 61 no full window starts.
    const LearningAxes a = with_baseline(62);
    EXPECT_FALSE(a.learning_assemblies_to_pi1_0_8);
    EXPECT_FALSE(a.learning_assemblies_to_pi1_0_9);
}

TEST_F(EightyAxes, CoverageCountsLearningVisitsUntilNinetyPercentOfItsStatesWereSeen) {
    // No baseline: keys in order {1} {2} | {1} {3} | {4} | {2} {5} (assemblies 1, 15, 25,
    // 70), 5 distinct, all 5 wanted (ceil 4.5): the fifth new one is the seventh visit.
    EXPECT_EQ(with_baseline(0).coverage_visits_90, 7u);
    // From assembly 11: {1} {3} {4} {2} {5}, each new: the fifth visit.
    EXPECT_EQ(with_baseline(10).coverage_visits_90, 5u);
    // After 70 nothing is visited.
    EXPECT_FALSE(with_baseline(70).coverage_visits_90);
}

TEST_F(EightyAxes, VisitsPerLearningAssembly) {
    // Learning 11..80 (70 assemblies): 11..30 visit 2 (40), 31..55 1 but 40 none (24),
    // 56..80 2 and 70 3 (51): 115 visits.
    ASSERT_TRUE(with_baseline(10).visits_per_assembly);
    EXPECT_DOUBLE_EQ(*with_baseline(10).visits_per_assembly, 115.0 / 70.0);
    EXPECT_FALSE(with_baseline(80).visits_per_assembly);
}

TEST(LearningAxes, NinetyPercentOfTenStatesIsTheNinthNewOne) {
    SeriesLog log;
    // One baseline assembly visiting key 9 (not counted), then one learning assembly
    // visiting 1 1 2 3 4 5 6 7 8 1 9 10: 10 distinct, 9 wanted, the ninth (9) at visit 11.
    log.on_assembly(finished(1, 1, 1, 1, 1), 0);
    log.on_branch_point(branch(1, 0, {9}));
    const std::int32_t keys[] = {1, 1, 2, 3, 4, 5, 6, 7, 8, 1, 9, 10};
    log.on_assembly(finished(2, 1, 1, 10, 12), 0);
    std::uint32_t index = 0;
    for (std::int32_t k : keys) {
        log.on_branch_point(branch(2, index++, {k, 0}));
    }
    const LearningAxes a = learning_axes(log.rows(), log.branch_points(), 1);
    EXPECT_EQ(a.coverage_visits_90, 11u);
    EXPECT_EQ(a.visits_per_assembly, 12.0);
}

TEST_F(EightyAxes, VisitsBeforeEachAssemblyFromTheFirst) {
    const std::vector<std::uint64_t> before = visits_before(log_.rows());
    ASSERT_EQ(before.size(), 80u);
    EXPECT_EQ(before[0], 0u);
    EXPECT_EQ(before[1], 2u);
    EXPECT_EQ(before[30], 60u);  // assembly 31, after thirty of 2
    EXPECT_EQ(before[41], 70u);  // assembly 42: 31..39 and 41 one each, 40 none
}

TEST(LearningAxes, TheBaselineIsTheLeadingPhasesThatStoreNoMoves) {
    const Experiment& basic = find_experiment("basic");
    SeriesPlan plan;
    plan.phases = phases_for(basic, basic.learner, 150, 30);
    EXPECT_EQ(baseline_assemblies(plan), 30u);
    plan.phases = phases_for(basic, basic.learner, 150, 0);
    EXPECT_EQ(baseline_assemblies(plan), 0u);
    const Experiment& bold = find_experiment("bold-move");
    plan.phases = phases_for(bold, bold.learner, 150, 30);
    EXPECT_EQ(baseline_assemblies(plan), 30u);
}

}  // namespace
}  // namespace mitpar::series

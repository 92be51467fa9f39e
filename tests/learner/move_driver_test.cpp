#include "learner/move_driver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "learner/backtracking.hpp"

namespace mitpar::learner {
namespace {

constexpr double kIncZ = 0.1;
constexpr double kIncX = 0.01;
constexpr double kIncT = 0.001;

// The text's reading of a rejected step (undone); Appendix D's has its own tests below.
LearnerConfig test_config() {
    LearnerConfig c;
    c.keep_rejected_steps = false;
    c.increment_z = kIncZ;
    c.increment_x = kIncX;
    c.increment_theta = kIncT;
    c.x_theta_coupling = 4.0;
    c.force_limit = 2.0;
    c.z_finish_position = 0.0;
    c.largest_z_error = 0.05;
    c.finish_force = 10.0;
    return c;
}

// A settled measurement at the commanded pose with |eq. 2.1| = fx.
Measurement at(const GripCommand& c, double fx, double fz = 0.0) {
    return {fx, fz, 0.0, c.x, c.z, c.theta};
}

const GripCommand kStart{0.0, 1.0, 0.0};

// The pose `xs` X increments and `ts` Θ increments (each with its coupled X) from the origin.
void expect_pose(const GripCommand& got, int xs, int ts, double z) {
    EXPECT_NEAR(got.x, xs * kIncX + ts * 4.0 * kIncT, 1e-12);
    EXPECT_NEAR(got.theta, ts * kIncT, 1e-12);
    EXPECT_NEAR(got.z, z, 1e-12);
}

class MoveDriverTest : public ::testing::Test {
  protected:
    // Approach one increment, then hit the limit with f.
    StepResult to_branch_point(MoveDriver& d, double f) {
        const StepResult first = d.step(at(kStart, 1.0));
        EXPECT_EQ(first.events, 0);
        expect_pose(first.command, 0, 0, 0.9);
        const StepResult r = d.step(at(first.command, f));
        EXPECT_TRUE(r.events & event::kBranchPoint);
        return r;
    }

    FixedStateTable<64> table_;
};

TEST_F(MoveDriverTest, SearchTreeOrderAndUndo) {
    MoveDriver d(test_config(), table_, 1);
    StepResult r = to_branch_point(d, 3.0);
    const int x1 = d.current_branch_point().first_x_direction;
    const int ta = d.current_branch_point().theta_direction_first_x;
    const int tb = d.current_branch_point().theta_direction_second_x;
    EXPECT_EQ(r.branch, SearchBranch::kX1);
    expect_pose(r.command, x1, 0, 0.9);

    r = d.step(at(r.command, 2.5));  // fell: again
    EXPECT_EQ(r.branch, SearchBranch::kX1);
    expect_pose(r.command, 2 * x1, 0, 0.9);

    r = d.step(at(r.command, 2.7));  // rose: undo it, Θ from the best X point
    EXPECT_TRUE(r.events & event::kBranchAbandoned);
    EXPECT_EQ(r.branch, SearchBranch::kX1ThetaA);
    expect_pose(r.command, x1, ta, 0.9);

    r = d.step(at(r.command, 2.6));  // rose vs 2.5: the other Θ, from the same point
    EXPECT_EQ(r.branch, SearchBranch::kX1ThetaB);
    expect_pose(r.command, x1, -ta, 0.9);

    r = d.step(at(r.command, 2.4));
    EXPECT_EQ(r.branch, SearchBranch::kX1ThetaB);
    expect_pose(r.command, x1, -2 * ta, 0.9);

    // Rose: every move of the first X direction is undone, the second starts at the origin.
    // The printed arm "7" left t_move_direction at 2 and skipped this subtree (slip 3).
    r = d.step(at(r.command, 2.45));
    EXPECT_EQ(r.branch, SearchBranch::kX2);
    expect_pose(r.command, -x1, 0, 0.9);

    r = d.step(at(r.command, 3.5));  // rose vs the origin's 3.0
    EXPECT_EQ(r.branch, SearchBranch::kX2ThetaA);
    expect_pose(r.command, 0, tb, 0.9);

    // The coupled X follows the Θ step in this branch too (printed arm "11": slip 2).
    r = d.step(at(r.command, 3.1));
    EXPECT_EQ(r.branch, SearchBranch::kX2ThetaB);
    expect_pose(r.command, 0, -tb, 0.9);

    r = d.step(at(r.command, 3.2));  // the whole tree searched
    EXPECT_TRUE(r.events & event::kFailure);
    EXPECT_EQ(r.outcome, Outcome::kFailure);
    EXPECT_EQ(r.reason, Reason::kSearchExhausted);
    expect_pose(r.command, 0, 0, 0.9);
    EXPECT_TRUE(d.done());

    const AssemblyMetrics& m = d.record().metrics;
    EXPECT_EQ(m.total_x_moves, 6u);  // +1 +1, -1 undo, -1 undo, -1, +1 undo
    EXPECT_EQ(m.total_theta_moves, 10u);
    EXPECT_EQ(m.branch_points, 1u);
    EXPECT_EQ(m.necessary_x_moves, 0u);
    ASSERT_EQ(d.record().count, 1u);
    EXPECT_EQ(d.record().points[0].net_x, 0);

    // Done: the command holds.
    const StepResult after = d.step(at(r.command, 9.0));
    expect_pose(after.command, 0, 0, 0.9);
    EXPECT_EQ(after.events, 0);
}

// Appendix D (the default): a rejected step stays made; Θ starts where it left the peg and a
// Θ reversal turns round where it is; only the change of X direction undoes (arm 7).
TEST_F(MoveDriverTest, AppendixDKeepsRejectedSteps) {
    LearnerConfig c = test_config();
    c.keep_rejected_steps = true;
    MoveDriver d(c, table_, 1);
    StepResult r = to_branch_point(d, 3.0);
    const int x1 = d.current_branch_point().first_x_direction;
    const int ta = d.current_branch_point().theta_direction_first_x;
    const int tb = d.current_branch_point().theta_direction_second_x;
    expect_pose(r.command, x1, 0, 0.9);
    r = d.step(at(r.command, 2.5));  // fell: again
    expect_pose(r.command, 2 * x1, 0, 0.9);

    r = d.step(at(r.command, 2.7));  // rose: Θ from here (arm 3), the X step kept
    EXPECT_EQ(r.branch, SearchBranch::kX1ThetaA);
    expect_pose(r.command, 2 * x1, ta, 0.9);
    r = d.step(at(r.command, 2.65));  // fell against the kept step's 2.7: again (arm 4)
    EXPECT_EQ(r.branch, SearchBranch::kX1ThetaA);
    expect_pose(r.command, 2 * x1, 2 * ta, 0.9);
    r = d.step(at(r.command, 2.8));  // rose: turn round where it is (arm 5)
    EXPECT_EQ(r.branch, SearchBranch::kX1ThetaB);
    expect_pose(r.command, 2 * x1, ta, 0.9);
    r = d.step(at(r.command, 2.9));  // rose again: undo all, the other X direction (arm 7)
    EXPECT_EQ(r.branch, SearchBranch::kX2);
    expect_pose(r.command, -x1, 0, 0.9);
    r = d.step(at(r.command, 3.5));  // rose vs the origin's 3.0: Θ from here (arm 9)
    EXPECT_EQ(r.branch, SearchBranch::kX2ThetaA);
    expect_pose(r.command, -x1, tb, 0.9);
    r = d.step(at(r.command, 3.6));  // rose: turn round (arm 11)
    EXPECT_EQ(r.branch, SearchBranch::kX2ThetaB);
    expect_pose(r.command, -x1, 0, 0.9);
    r = d.step(at(r.command, 3.7));  // rose: the tree is searched, all undone
    EXPECT_EQ(r.reason, Reason::kSearchExhausted);
    expect_pose(r.command, 0, 0, 0.9);

    const AssemblyMetrics& m = d.record().metrics;
    EXPECT_EQ(m.total_x_moves, 6u);      // +1 +1, -3 to the second direction, +1 undo
    EXPECT_EQ(m.total_theta_moves, 6u);  // +1 +1 -1, the -1 of arm 7's undo, +1 -1
    EXPECT_EQ(d.record().points[0].net_x, 0);
}

TEST_F(MoveDriverTest, AppendixDRecordsTheKeptStepAsAMoveMade) {
    // The X step that raised the forces is part of the branch point's correction: net X and
    // the necessary and total X moves count it (Appendix D: move = first_x_direction ×
    // x1_moves, x1_moves counting the rejected step).
    LearnerConfig c = test_config();
    c.keep_rejected_steps = true;
    MoveDriver d(c, table_, 4);
    StepResult r = to_branch_point(d, 3.0);
    const int x1 = d.current_branch_point().first_x_direction;
    const int ta = d.current_branch_point().theta_direction_first_x;
    r = d.step(at(r.command, 3.2));  // X1 rose
    expect_pose(r.command, x1, ta, 0.9);
    r = d.step(at(r.command, 1.0));  // Θ brought it under the limit
    EXPECT_TRUE(r.events & event::kBranchResolved);
    expect_pose(r.command, x1, ta, 0.8);
    const AssemblyRecord& rec = d.record();
    ASSERT_EQ(rec.count, 1u);
    EXPECT_EQ(rec.points[0].net_x, x1);
    EXPECT_EQ(rec.points[0].net_theta, ta);
    EXPECT_EQ(rec.metrics.total_x_moves, 1u);
    EXPECT_EQ(rec.metrics.necessary_x_moves, 1u);
}

TEST_F(MoveDriverTest, EachBranchPointStartsFromZeroMoves) {
    // The printed x_move_direction == 2 arm resets x2_moves twice and never x1_moves, so
    // the next branch point inherits the first direction's moves (slip 1).
    MoveDriver d(test_config(), table_, 2);
    StepResult r = to_branch_point(d, 3.0);
    const int x1 = d.current_branch_point().first_x_direction;
    r = d.step(at(r.command, 3.2));  // X1 rose at once
    r = d.step(at(r.command, 3.3));  // X1+ΘA rose
    r = d.step(at(r.command, 3.4));  // X1+ΘB rose
    EXPECT_EQ(r.branch, SearchBranch::kX2);
    expect_pose(r.command, -x1, 0, 0.9);
    r = d.step(at(r.command, 2.5));
    expect_pose(r.command, -2 * x1, 0, 0.9);
    r = d.step(at(r.command, 1.0));  // under the limit: back to the NAP
    EXPECT_TRUE(r.events & event::kBranchResolved);
    EXPECT_EQ(r.branch, SearchBranch::kNone);
    expect_pose(r.command, -2 * x1, 0, 0.8);

    r = d.step(at(r.command, 3.0));  // second branch point
    ASSERT_TRUE(r.events & event::kBranchPoint);
    const int x1b = d.current_branch_point().first_x_direction;
    expect_pose(r.command, -2 * x1 + x1b, 0, 0.8);
    r = d.step(at(r.command, 1.0));
    EXPECT_TRUE(r.events & event::kBranchResolved);

    const AssemblyRecord& rec = d.record();
    ASSERT_EQ(rec.count, 2u);
    EXPECT_EQ(rec.points[0].net_x, -2 * x1);
    EXPECT_EQ(rec.points[0].net_theta, 0);
    EXPECT_EQ(rec.points[1].net_x, x1b);
    EXPECT_EQ(rec.total_net_x, -2 * x1 + x1b);
    EXPECT_EQ(rec.metrics.total_x_moves, 5u);  // 1 + 1 undo + 2 + 1
    EXPECT_EQ(rec.metrics.necessary_x_moves, static_cast<std::uint32_t>(std::abs(-2 * x1 + x1b)));
    EXPECT_EQ(rec.metrics.branch_points, 2u);
}

TEST_F(MoveDriverTest, BasicLimitReleasesUnderTheUpperLimit) {
    MoveDriver d(test_config(), table_, 3);
    StepResult r = to_branch_point(d, 3.0);
    r = d.step(at(r.command, 1.5));
    EXPECT_TRUE(r.events & event::kBranchResolved);
}

TEST_F(MoveDriverTest, HysteresisCorrectsDownToTheLowerLimit) {
    LearnerConfig c = test_config();
    c.hysteresis = true;
    c.lower_force_limit = 0.5;  // Test4: 2 and 0.5
    MoveDriver d(c, table_, 3);
    StepResult r = to_branch_point(d, 3.0);
    const int x1 = d.current_branch_point().first_x_direction;
    r = d.step(at(r.command, 1.5));  // under 2 but over 0.5: keep correcting
    EXPECT_EQ(r.branch, SearchBranch::kX1);
    expect_pose(r.command, 2 * x1, 0, 0.9);
    r = d.step(at(r.command, 0.4));
    EXPECT_TRUE(r.events & event::kBranchResolved);
    EXPECT_FALSE(r.events & event::kBestEffort);
    expect_pose(r.command, 2 * x1, 0, 0.8);
}

TEST_F(MoveDriverTest, HysteresisDoesTheBestItCould) {
    LearnerConfig c = test_config();
    c.hysteresis = true;
    MoveDriver d(c, table_, 4);
    StepResult r = to_branch_point(d, 3.0);
    const int x1 = d.current_branch_point().first_x_direction;
    r = d.step(at(r.command, 1.5));
    r = d.step(at(r.command, 0.8));
    r = d.step(at(r.command, 1.0));  // rose while under the upper limit
    EXPECT_TRUE(r.events & event::kBranchResolved);
    EXPECT_TRUE(r.events & event::kBestEffort);
    expect_pose(r.command, 2 * x1, 0, 0.8);  // back to the 0.8 point, on along the NAP
    EXPECT_EQ(d.record().points[0].net_x, 2 * x1);
    EXPECT_EQ(d.record().metrics.total_x_moves, 4u);
}

TEST_F(MoveDriverTest, FinishingDuringACorrectionKeepsTheBranchPoint) {
    // Block 4 runs before block 5; the printed code then drops the open branch point and
    // its moves from sum_of_x_moves (slip 5).
    MoveDriver d(test_config(), table_, 5);
    StepResult r = to_branch_point(d, 3.0);
    const int x1 = d.current_branch_point().first_x_direction;
    const StateKey key = d.current_branch_point().key;
    r = d.step(at(r.command, 2.5));
    GripCommand bottom = r.command;
    bottom.z = 0.02;  // within the Z error of the bottom
    r = d.step(at(bottom, 0.0, 12.0));
    EXPECT_TRUE(r.events & event::kSuccess);
    EXPECT_EQ(r.reason, Reason::kReachedBottom);
    ASSERT_EQ(d.record().count, 1u);
    EXPECT_EQ(d.record().points[0].net_x, 2 * x1);
    EXPECT_EQ(d.record().total_net_x, 2 * x1);
    ASSERT_EQ(backtrack(d.record(), table_).status, BacktrackStatus::kOk);
    EXPECT_EQ(table_.find(key)->distance[0], 2 * x1);
}

TEST_F(MoveDriverTest, FinishNeedsBothDepthAndForce) {
    MoveDriver d(test_config(), table_, 6);
    StepResult r = d.step(at({0.0, 0.02, 0.0}, 0.0, 5.0));  // deep, but |Fz| under 10
    EXPECT_FALSE(r.events & event::kSuccess);
    d.begin_assembly();
    r = d.step(at({0.0, 0.3, 0.0}, 0.0, 12.0));  // force, but not deep
    EXPECT_FALSE(r.events & event::kSuccess);
    d.begin_assembly();
    r = d.step(at({0.0, 0.04, 0.0}, 0.0, -12.0));  // |Fz|
    EXPECT_TRUE(r.events & event::kSuccess);
    EXPECT_EQ(d.record().metrics.branch_points, 0u);  // a zero-move assembly
}

TEST_F(MoveDriverTest, MoveLimitFailsAndUndoes) {
    LearnerConfig c = test_config();
    c.max_moves_per_branch_point = 3;
    MoveDriver d(c, table_, 7);
    StepResult r = to_branch_point(d, 3.0);
    r = d.step(at(r.command, 2.9));
    r = d.step(at(r.command, 2.8));
    r = d.step(at(r.command, 2.7));
    EXPECT_EQ(r.outcome, Outcome::kFailure);
    EXPECT_EQ(r.reason, Reason::kMoveLimit);
    expect_pose(r.command, 0, 0, 0.9);
}

TEST_F(MoveDriverTest, UsesExperienceForTheFirstXDirection) {
    // Find the state this script reaches, teach it "move -X", and replay with many seeds.
    StateKey key;
    {
        MoveDriver probe(test_config(), table_, 0);
        to_branch_point(probe, 3.0);
        key = probe.current_branch_point().key;
    }
    ASSERT_EQ(table_.record_distance(key, -4), TableStatus::kOk);
    for (std::uint64_t seed = 0; seed < 16; ++seed) {
        MoveDriver d(test_config(), table_, seed);
        const StepResult r = to_branch_point(d, 3.0);
        EXPECT_EQ(d.current_branch_point().first_x_direction, -1) << seed;
        EXPECT_TRUE(d.current_branch_point().known);
        expect_pose(r.command, -1, 0, 0.9);
        EXPECT_EQ(d.record().metrics.new_states, 0u);
        EXPECT_EQ(d.record().metrics.states_visited, 1u);
    }
    LearnerConfig c = test_config();
    c.use_experience = false;
    int minus = 0;
    for (std::uint64_t seed = 0; seed < 32; ++seed) {
        MoveDriver d(c, table_, seed);
        to_branch_point(d, 3.0);
        minus += d.current_branch_point().first_x_direction < 0 ? 1 : 0;
    }
    EXPECT_GT(minus, 4);
    EXPECT_LT(minus, 28);
}

TEST_F(MoveDriverTest, ForceDerivativesComeFromTheLastNapIncrement) {
    LearnerConfig c = test_config();
    c.state_set = StateSet::kTest6;  // ΔFx/ΔZ, ΔFθ/ΔZ, Z
    c.ranges[static_cast<std::size_t>(StateQuantity::kDFxDz)] = {-40.0, 40.0, 6};
    c.ranges[static_cast<std::size_t>(StateQuantity::kDFthetaDz)] = {-120.0, 120.0, 6};
    c.ranges[static_cast<std::size_t>(StateQuantity::kZ)] = {0.0, 3.0, 6};
    MoveDriver d(c, table_, 8);
    StepResult r = d.step({0.5, 0.0, 1.0, 0.0, 1.0, 0.0});
    r = d.step({2.5, 0.0, -2.0, 0.0, 0.9, 0.0});
    ASSERT_TRUE(r.events & event::kBranchPoint);
    const StateKey& k = d.current_branch_point().key;
    EXPECT_EQ(k.count, 3);
    // ΔFx/ΔZ = 2.0 / -0.1 = -20 in [-40, 40] x 6 -> 1; ΔFθ/ΔZ = -3 / -0.1 = 30 in
    // [-120, 120] x 6 -> 3; Z 0.9 in [0, 3] x 6 -> 1.
    EXPECT_EQ(k.index[0], 1);
    EXPECT_EQ(k.index[1], 3);
    EXPECT_EQ(k.index[2], 1);
}

TEST_F(MoveDriverTest, BoldMoveMakesTheWholeCorrection) {
    LearnerConfig c = test_config();
    c.bold_move = true;
    StateKey key;
    {
        MoveDriver probe(c, table_, 0);
        to_branch_point(probe, 3.0);
        key = probe.current_branch_point().key;
        EXPECT_FALSE(probe.current_branch_point().bold);  // new state: learning behaviour
    }
    for (int v : {17, 19, 18, 18}) {
        ASSERT_EQ(table_.record_distance(key, v), TableStatus::kOk);
    }
    MoveDriver d(c, table_, 9);
    StepResult r = to_branch_point(d, 3.0);
    EXPECT_TRUE(r.events & event::kBoldMove);
    EXPECT_EQ(r.branch, SearchBranch::kBold);
    // 18 X increments and 0.18 in x -0.25 rad/in = -45 Θ increments, all at once, the Θ
    // carrying its coupled X (4 in/rad) as a search's Θ steps do: X 0.18 - 0.18 = 0.
    EXPECT_NEAR(r.command.x, 0.18 - 4.0 * 0.045, 1e-12);
    EXPECT_NEAR(r.command.theta, -0.045, 1e-12);
    r = d.step(at(r.command, 1.0));
    EXPECT_TRUE(r.events & event::kBranchResolved);
    r = d.step(at(r.command, 1.0));  // on along the NAP
    GripCommand bottom = r.command;
    bottom.z = 0.0;
    r = d.step(at(bottom, 0.0, 12.0));
    ASSERT_EQ(r.outcome, Outcome::kSuccess);
    // Figure 4.5, assembly 1: one branch point, necessary = total = 18.
    const AssemblyMetrics& m = d.record().metrics;
    EXPECT_EQ(m.branch_points, 1u);
    EXPECT_EQ(m.necessary_x_moves, 18u);
    EXPECT_EQ(m.total_x_moves, 18u);
    EXPECT_EQ(m.new_states, 0u);
    EXPECT_EQ(d.record().points[0].net_x, 18);
    EXPECT_EQ(d.record().points[0].net_theta, -45);
    EXPECT_TRUE(d.record().points[0].bold);
}

TEST_F(MoveDriverTest, ShortBoldMoveGoesOnSearchingTheStoredWay) {
    LearnerConfig c = test_config();
    c.bold_move = true;
    c.bold_theta_per_x = 0.0;
    StateKey key;
    {
        MoveDriver probe(c, table_, 0);
        to_branch_point(probe, 3.0);
        key = probe.current_branch_point().key;
    }
    ASSERT_EQ(table_.record_distance(key, -5), TableStatus::kOk);
    MoveDriver d(c, table_, 10);
    StepResult r = to_branch_point(d, 3.0);
    EXPECT_NEAR(r.command.x, -0.05, 1e-12);
    r = d.step(at(r.command, 2.5));  // still over: search from the bold pose, towards -X
    EXPECT_EQ(r.branch, SearchBranch::kX1);
    EXPECT_NEAR(r.command.x, -0.06, 1e-12);
    r = d.step(at(r.command, 1.0));
    EXPECT_TRUE(r.events & event::kBranchResolved);
    EXPECT_EQ(d.record().points[0].net_x, -6);
    EXPECT_EQ(d.record().metrics.total_x_moves, 6u);
}

TEST_F(MoveDriverTest, RecordOverflowIsReportedAndDistancesStayExact) {
    MoveDriver d(test_config(), table_, 11);
    GripCommand c = d.step(at(kStart, 1.0)).command;
    std::int32_t sum = 0;
    bool overflow_seen = false;
    for (std::size_t i = 0; i < kMaxBranchPoints + 3; ++i) {
        StepResult r = d.step(at(c, 3.0));
        ASSERT_TRUE(r.events & event::kBranchPoint);
        sum += d.current_branch_point().first_x_direction;
        r = d.step(at(r.command, 1.0));
        overflow_seen |= (r.events & event::kRecordOverflow) != 0;
        c = r.command;
        c.z = 0.9;  // stay above the bottom
    }
    EXPECT_TRUE(overflow_seen);
    EXPECT_EQ(d.record().count, kMaxBranchPoints);
    EXPECT_EQ(d.record().dropped, 3u);
    EXPECT_EQ(d.record().total_net_x, sum);
    EXPECT_EQ(d.record().metrics.branch_points, kMaxBranchPoints + 3);
}

TEST_F(MoveDriverTest, BadInputFailsCleanly) {
    LearnerConfig c = test_config();
    c.increment_x = -1.0;
    MoveDriver bad(c, table_, 12);
    EXPECT_EQ(bad.begin_assembly(), ConfigField::kIncrementX);
    StepResult r = bad.step(at(kStart, 0.0));
    EXPECT_EQ(r.reason, Reason::kInvalidConfig);
    EXPECT_NEAR(r.command.z, 1.0, 1e-12);  // holds where it is

    MoveDriver d(test_config(), table_, 12);
    r = d.step(at(kStart, std::nan("")));
    EXPECT_EQ(r.outcome, Outcome::kFailure);
    EXPECT_EQ(r.reason, Reason::kInvalidMeasurement);

    MoveDriver e(test_config(), table_, 12);
    e.step(at(kStart, 1.0));
    e.abort();
    EXPECT_EQ(e.record().metrics.reason, Reason::kAborted);
}

TEST_F(MoveDriverTest, SameSeedSameAssembly) {
    auto run = [&](std::uint64_t seed) {
        MoveDriver d(test_config(), table_, seed);
        std::vector<double> xs;
        GripCommand c = kStart;
        const double forces[] = {1, 3, 3.1, 3.2, 2.9, 2.8, 2.9, 1.0, 1.0, 3, 1.0};
        for (double f : forces) {
            c = d.step(at(c, f)).command;
            xs.push_back(c.x);
            xs.push_back(c.theta);
        }
        return xs;
    };
    EXPECT_EQ(run(77), run(77));
    bool differs = false;
    for (std::uint64_t s = 0; s < 8 && !differs; ++s) {
        differs = run(s) != run(77);
    }
    EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace mitpar::learner

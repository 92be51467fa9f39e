#include "learner/decisions.hpp"

#include <gtest/gtest.h>

namespace mitpar::learner {
namespace {

StateEntry entry(std::initializer_list<int> distances, std::uint32_t visits) {
    StateEntry e;
    e.key.count = 5;
    std::size_t i = 0;
    for (int d : distances) {
        e.distance[i++] = static_cast<std::int16_t>(d);
    }
    e.visits = visits;
    return e;
}

TEST(Decisions, MeanUsesOnlyTheFilledSlots) {
    // Figure 2.5 row "3 2 5 0 5 -8 -9 -8 -12 0 0 0 0 0 0 4".
    EXPECT_DOUBLE_EQ(mean_distance(entry({-8, -9, -8, -12}, 4)), -9.25);
}

TEST(Decisions, MeanDividesByTenOnceTheRingIsFull) {
    // Figure 2.5 row "3 2 3 2 0 -2 1 1 1 1 1 3 2 1 -2 34": the ten sum to 7. The printed
    // best_move divides by number_of_visits (7 / 34) instead (slip); the mean is 0.7.
    EXPECT_DOUBLE_EQ(mean_distance(entry({-2, 1, 1, 1, 1, 1, 3, 2, 1, -2}, 34)), 0.7);
}

TEST(Decisions, TheSumAndCountAreOfTheFilledSlotsAndTheMeanIsTheirQuotientToTheLastBit) {
    const StateEntry partial = entry({-8, -9, -8, -12}, 4);
    EXPECT_EQ(saved_distances(partial), 4u);
    EXPECT_EQ(distance_sum(partial), -37);
    const StateEntry full = entry({-2, 1, 1, 1, 1, 1, 3, 2, 1, -2}, 34);
    EXPECT_EQ(saved_distances(full), 10u);
    EXPECT_EQ(distance_sum(full), 7);
    EXPECT_EQ(saved_distances(entry({}, 0)), 0u);
    EXPECT_EQ(mean_distance(entry({}, 0)), 0.0);
    // The distances added one by one in double precision give the very same mean, the
    // int16 extremes included.
    Random r(7);
    for (int trial = 0; trial < 1000; ++trial) {
        StateEntry e;
        e.visits = 1 + r.next_u32() % 30;
        for (std::int16_t& d : e.distance) {
            d = static_cast<std::int16_t>(r.next_u32());
        }
        const std::uint32_t used = e.visits < kSavedMoves ? e.visits : kSavedMoves;
        double sum = 0.0;
        for (std::uint32_t i = 0; i < used; ++i) {
            sum += e.distance[i];
        }
        EXPECT_EQ(mean_distance(e), sum / static_cast<double>(used)) << trial;
    }
}

TEST(Decisions, KnownStateMovesTowardsTheMeanSign) {
    FixedStateTable<8> table;
    StateKey k;
    k.count = 5;
    k.index = {3, 2, 5, 0, 4, 0, 0};
    ASSERT_EQ(table.record_distance(k, -16), TableStatus::kOk);
    ASSERT_EQ(table.record_distance(k, 10), TableStatus::kOk);
    Random r(1), untouched(1);
    MoveAdvice a = best_move(table, k, r);
    EXPECT_TRUE(a.known);
    EXPECT_EQ(a.direction, -1);
    EXPECT_EQ(a.distance_sum, -6);
    EXPECT_EQ(a.distances, 2u);
    EXPECT_DOUBLE_EQ(a.mean(), -3.0);
    EXPECT_EQ(r.next_u32(), untouched.next_u32());  // no dice for a known state

    ASSERT_EQ(table.record_distance(k, 6), TableStatus::kOk);  // mean 0: ">= 0.0" -> +1
    a = best_move(table, k, r);
    EXPECT_EQ(a.direction, 1);
}

TEST(Decisions, NewStateRollsTheDice) {
    FixedStateTable<8> table;
    StateKey k;
    k.count = 5;
    int plus = 0, minus = 0;
    Random r(5);
    for (int i = 0; i < 200; ++i) {
        const MoveAdvice a = best_move(table, k, r);
        EXPECT_FALSE(a.known);
        EXPECT_EQ(a.distances, 0u);
        EXPECT_EQ(a.mean(), 0.0);
        (a.direction > 0 ? plus : minus)++;
    }
    EXPECT_GT(plus, 50);
    EXPECT_GT(minus, 50);
}

TEST(Decisions, BoldCorrectionIsTheWholeMean) {
    LearnerConfig c;  // 0.010 in, 0.001 rad, -0.25 rad of Θ per inch of X
    BoldCorrection b = bold_correction(-9.25, c);
    EXPECT_EQ(b.x_increments, -9);
    EXPECT_EQ(b.theta_increments, 23);  // -0.09 in * -0.25 = +0.0225 rad
    c.bold_theta_per_x = 0.0;
    b = bold_correction(17.6, c);
    EXPECT_EQ(b.x_increments, 18);
    EXPECT_EQ(b.theta_increments, 0);
}

}  // namespace
}  // namespace mitpar::learner

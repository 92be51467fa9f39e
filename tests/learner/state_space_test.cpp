#include "learner/state_space.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace mitpar::learner {
namespace {

TEST(StateSpace, SixLevelsSpanTheRange) {
    const StateRange r{-3.0, 3.0, 6};  // one level per unit
    EXPECT_EQ(discretise(-3.0, r, false), 0);
    EXPECT_EQ(discretise(-2.01, r, false), 0);
    EXPECT_EQ(discretise(-2.0, r, false), 1);
    EXPECT_EQ(discretise(0.5, r, false), 3);
    EXPECT_EQ(discretise(2.99, r, false), 5);
    EXPECT_EQ(discretise(3.0, r, false), 5);  // the top belongs to the last level
}

TEST(StateSpace, BasicRangeTakesTheNearestEnd) {
    const StateRange r{-1.0, 1.0, 10};
    EXPECT_EQ(discretise(1.1, r, false), 9);
    EXPECT_EQ(discretise(25.0, r, false), 9);
    EXPECT_EQ(discretise(-1.5, r, false), 0);
}

TEST(StateSpace, FlexibleRangeKeepsCountingPastTheEnds) {
    // §4.3.2: range ±1 lb, 10 levels (0 to 9), 1.1 lb -> 10.
    const StateRange r{-1.0, 1.0, 10};
    EXPECT_EQ(discretise(1.1, r, true), 10);
    EXPECT_EQ(discretise(1.45, r, true), 12);
    EXPECT_EQ(discretise(-1.1, r, true), -1);
    EXPECT_EQ(discretise(-1.5, r, true), -3);
    EXPECT_EQ(discretise(0.05, r, true), 5);  // inside the range nothing changes
    EXPECT_EQ(discretise(1e9, r, true), INT16_MAX);
}

TEST(StateSpace, LayoutsFollowTheThesis) {
    const StateSample s{1, 2, 3, 4, 5, 6, 7};
    auto values = [&](StateSet set) {
        const StateSetLayout l = layout_of(set);
        std::vector<double> v;
        for (std::size_t i = 0; i < l.count; ++i) {
            v.push_back(value_of(s, l.quantities[i]));
        }
        return v;
    };
    EXPECT_EQ(values(StateSet::kDefault5), (std::vector<double>{1, 3, 4, 6, 7}));
    EXPECT_EQ(values(StateSet::kFull7), (std::vector<double>{1, 2, 3, 4, 5, 6, 7}));
    EXPECT_EQ(values(StateSet::kTest5), (std::vector<double>{1, 3, 7}));
    EXPECT_EQ(values(StateSet::kTest6), (std::vector<double>{4, 6, 7}));
}

TEST(StateSpace, KeyUsesEachQuantitysOwnRange) {
    StateRanges ranges{};
    for (StateRange& r : ranges) {
        r = {0.0, 6.0, 6};
    }
    ranges[static_cast<std::size_t>(StateQuantity::kZ)] = {0.0, 60.0, 6};
    const StateSample s{0.5, 1.5, 2.5, 3.5, 4.5, 5.5, 35.0};
    const StateKey k = make_key(s, StateSet::kDefault5, ranges, false);
    EXPECT_EQ(k.count, 5);
    EXPECT_EQ(k.index[0], 0);
    EXPECT_EQ(k.index[1], 2);
    EXPECT_EQ(k.index[2], 3);
    EXPECT_EQ(k.index[3], 5);
    EXPECT_EQ(k.index[4], 3);
    EXPECT_EQ(k.index[5], 0);
    EXPECT_EQ(k.index[6], 0);
}

}  // namespace
}  // namespace mitpar::learner

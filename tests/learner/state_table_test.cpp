#include "learner/state_table.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "tests/learner/keys.hpp"

namespace mitpar::learner {
namespace {

TEST(StateTable, NewStateGetsSlotZeroAndOneVisit) {
    FixedStateTable<8> table;
    bool was_new = false;
    EXPECT_EQ(table.record_distance(key5(3, 2, 5, 0, 5), -8, &was_new), TableStatus::kOk);
    EXPECT_TRUE(was_new);
    const StateEntry* e = table.find(key5(3, 2, 5, 0, 5));
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(e->visits, 1u);
    EXPECT_EQ(e->distance[0], -8);
    for (std::size_t i = 1; i < kSavedMoves; ++i) {
        EXPECT_EQ(e->distance[i], 0);
    }
    EXPECT_EQ(table.find(key5(3, 2, 5, 0, 4)), nullptr);
}

TEST(StateTable, RingSlotIsVisitsModTen) {
    FixedStateTable<8> table;
    const StateKey k = key5(1, 1, 1, 1, 1);
    for (int visit = 0; visit < 13; ++visit) {
        bool was_new = true;
        ASSERT_EQ(table.record_distance(k, 100 + visit, &was_new), TableStatus::kOk);
        EXPECT_EQ(was_new, visit == 0);
    }
    const StateEntry* e = table.find(k);
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(e->visits, 13u);
    // Visits 10, 11, 12 replaced slots 0, 1, 2 (the oldest data).
    EXPECT_EQ(e->distance[0], 110);
    EXPECT_EQ(e->distance[1], 111);
    EXPECT_EQ(e->distance[2], 112);
    EXPECT_EQ(e->distance[3], 103);
    EXPECT_EQ(e->distance[9], 109);
    EXPECT_EQ(table.size(), 1u);
}

TEST(StateTable, InsertionOrderIsKept) {
    FixedStateTable<16> table;
    for (int i = 9; i >= 0; --i) {
        ASSERT_EQ(table.record_distance(key5(i, 0, 0, 0, i), i), TableStatus::kOk);
    }
    ASSERT_EQ(table.size(), 10u);
    for (std::size_t n = 0; n < 10; ++n) {
        EXPECT_EQ(table.at(n).key.index[0], static_cast<std::int16_t>(9 - n));
    }
}

TEST(StateTable, FullTableRejectsNewStatesAndKeepsTheRest) {
    FixedStateTable<3> table;
    ASSERT_EQ(table.record_distance(key5(0, 0, 0, 0, 0), 1), TableStatus::kOk);
    ASSERT_EQ(table.record_distance(key5(0, 0, 0, 0, 1), 2), TableStatus::kOk);
    ASSERT_EQ(table.record_distance(key5(0, 0, 0, 0, 2), 3), TableStatus::kOk);
    EXPECT_TRUE(table.full());
    EXPECT_EQ(table.record_distance(key5(0, 0, 0, 0, 3), 4), TableStatus::kFull);
    EXPECT_EQ(table.size(), 3u);
    EXPECT_EQ(table.find(key5(0, 0, 0, 0, 3)), nullptr);
    for (int i = 0; i < 3; ++i) {
        const StateEntry* e = table.find(key5(0, 0, 0, 0, i));
        ASSERT_NE(e, nullptr);
        EXPECT_EQ(e->visits, 1u);
        EXPECT_EQ(e->distance[0], i + 1);
    }
    // Known states still learn when the table is full.
    EXPECT_EQ(table.record_distance(key5(0, 0, 0, 0, 1), -7), TableStatus::kOk);
    EXPECT_EQ(table.find(key5(0, 0, 0, 0, 1))->distance[1], -7);
}

TEST(StateTable, DimensionIsPartOfTheKey) {
    FixedStateTable<8> table;
    StateKey three;
    three.count = 3;
    three.index = {1, 2, 3, 0, 0, 0, 0};
    StateKey five = three;
    five.count = 5;
    ASSERT_EQ(table.record_distance(three, 1), TableStatus::kOk);
    EXPECT_EQ(table.find(five), nullptr);
}

TEST(StateTable, InvalidKeysAreRefused) {
    FixedStateTable<8> table;
    StateKey empty;
    EXPECT_EQ(table.record_distance(empty, 1), TableStatus::kInvalidKey);
    StateKey junk = key5(1, 2, 3, 4, 5);
    junk.index[6] = 9;  // beyond count
    EXPECT_EQ(table.record_distance(junk, 1), TableStatus::kInvalidKey);
    EXPECT_EQ(table.size(), 0u);
}

TEST(StateTable, DistancesSaturateAtInt16) {
    FixedStateTable<8> table;
    ASSERT_EQ(table.record_distance(key5(1, 1, 1, 1, 1), 100000), TableStatus::kOk);
    ASSERT_EQ(table.record_distance(key5(1, 1, 1, 1, 1), -100000), TableStatus::kOk);
    EXPECT_EQ(table.find(key5(1, 1, 1, 1, 1))->distance[0], INT16_MAX);
    EXPECT_EQ(table.find(key5(1, 1, 1, 1, 1))->distance[1], INT16_MIN);
}

TEST(StateTable, TruncateRebuildsLookup) {
    FixedStateTable<8> table;
    for (int i = 0; i < 6; ++i) {
        ASSERT_EQ(table.record_distance(key5(i, i, i, i, i), i), TableStatus::kOk);
    }
    table.truncate(2);
    EXPECT_EQ(table.size(), 2u);
    EXPECT_NE(table.find(key5(1, 1, 1, 1, 1)), nullptr);
    EXPECT_EQ(table.find(key5(2, 2, 2, 2, 2)), nullptr);
    bool was_new = false;
    ASSERT_EQ(table.record_distance(key5(5, 5, 5, 5, 5), 9, &was_new), TableStatus::kOk);
    EXPECT_TRUE(was_new);
    EXPECT_EQ(table.at(2).distance[0], 9);
}

TEST(StateTable, DefaultCapacityHoldsAllDistinctStates) {
    auto table = std::make_unique<LearnerStateTable>();
    ASSERT_GE(table->capacity(), 4096u);
    for (int i = 0; i < 4096; ++i) {
        ASSERT_EQ(table->record_distance(
                      key5(i % 6, (i / 6) % 6, (i / 36) % 6, (i / 216) % 6, i / 1296), i % 100),
                  TableStatus::kOk);
    }
    EXPECT_TRUE(table->full());
    for (int i = 0; i < 4096; i += 97) {
        const StateEntry* e =
            table->find(key5(i % 6, (i / 6) % 6, (i / 36) % 6, (i / 216) % 6, i / 1296));
        ASSERT_NE(e, nullptr);
        EXPECT_EQ(e->distance[0], i % 100);
    }
}

}  // namespace
}  // namespace mitpar::learner

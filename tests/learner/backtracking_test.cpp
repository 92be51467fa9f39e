#include "learner/backtracking.hpp"

#include <gtest/gtest.h>

#include <string>

#include "learner/table_text_format.hpp"

#include "tests/learner/keys.hpp"

namespace mitpar::learner {
namespace {

const StateKey kA = key5(3, 2, 5, 0, 2);
const StateKey kB = key5(2, 4, 0, 5, 1);
const StateKey kC = key5(1, 4, 0, 5, 1);

struct Move {
    StateKey key;
    std::int32_t net_x;
};

AssemblyRecord assembly(std::initializer_list<Move> moves, Outcome outcome = Outcome::kSuccess) {
    AssemblyRecord r;
    for (const Move& m : moves) {
        r.points[r.count].key = m.key;
        r.points[r.count++].net_x = m.net_x;
        r.total_net_x += m.net_x;
    }
    r.metrics.outcome = outcome;
    return r;
}

std::string dump(const StateTable& table) {
    char buf[4096];
    const TextResult r = dump_table_text(table, buf, sizeof buf);
    EXPECT_EQ(r.status, TextStatus::kOk);
    return std::string(buf, r.bytes);
}

TEST(Backtracking, HandComputedReplay) {
    FixedStateTable<16> table;
    // 1: A +3, B +2, A -1 -> final +4: distances A 4, B 1, A -1.
    BacktrackResult r = backtrack(assembly({{kA, 3}, {kB, 2}, {kA, -1}}), table);
    EXPECT_EQ(r.status, BacktrackStatus::kOk);
    EXPECT_EQ(r.added, 2u);
    EXPECT_EQ(r.updated, 1u);
    // 2: B -2, C +5 -> final +3: B 3, C 5.
    EXPECT_EQ(backtrack(assembly({{kB, -2}, {kC, 5}}), table).status, BacktrackStatus::kOk);
    // 3: failed: teaches nothing.
    EXPECT_EQ(backtrack(assembly({{kC, 7}}, Outcome::kFailure), table).status,
              BacktrackStatus::kNotSuccessful);
    // 4: A 0, C -2 -> final -2: A -2, C -2.
    EXPECT_EQ(backtrack(assembly({{kA, 0}, {kC, -2}}), table).status, BacktrackStatus::kOk);

    EXPECT_EQ(dump(table),
              "3 2 5 0 2 4 -1 -2 0 0 0 0 0 0 0 3\n"
              "2 4 0 5 1 1 3 0 0 0 0 0 0 0 0 2\n"
              "1 4 0 5 1 5 -2 0 0 0 0 0 0 0 0 2\n");
}

TEST(Backtracking, NewStatesGoToTheEndAndNeverOverwrite) {
    // The printed insert_new_data writes a new state over the entry after each
    // non-matching one, and adds nothing to an empty list (slip).
    FixedStateTable<16> table;
    ASSERT_EQ(backtrack(assembly({{kA, 1}}), table).added, 1u);
    ASSERT_EQ(backtrack(assembly({{kB, 1}}), table).added, 1u);
    ASSERT_EQ(backtrack(assembly({{kC, 1}}), table).added, 1u);
    ASSERT_EQ(table.size(), 3u);
    EXPECT_EQ(table.at(0).key, kA);
    EXPECT_EQ(table.at(1).key, kB);
    EXPECT_EQ(table.at(2).key, kC);
}

TEST(Backtracking, FullTableIsReportedAndKeepsWhatIsStored) {
    FixedStateTable<2> table;
    ASSERT_EQ(backtrack(assembly({{kA, 1}, {kB, 1}}), table).status, BacktrackStatus::kOk);
    const std::string before = dump(table);
    const BacktrackResult r = backtrack(assembly({{kC, 4}, {kA, -1}}), table);
    EXPECT_EQ(r.status, BacktrackStatus::kTableFull);
    EXPECT_EQ(r.rejected, 1u);
    EXPECT_EQ(r.updated, 1u);
    EXPECT_EQ(table.size(), 2u);
    EXPECT_EQ(dump(table),
              "3 2 5 0 2 2 -1 0 0 0 0 0 0 0 0 2\n"
              "2 4 0 5 1 1 0 0 0 0 0 0 0 0 0 1\n");
    EXPECT_NE(before, dump(table));
}

TEST(Backtracking, DroppedBranchPointsStillCountInTheDistances) {
    AssemblyRecord r = assembly({{kA, 2}});
    r.dropped = 1;
    r.total_net_x += 5;  // a later branch point the record had no room for
    FixedStateTable<4> table;
    EXPECT_EQ(backtrack(r, table).status, BacktrackStatus::kRecordOverflow);
    EXPECT_EQ(table.find(kA)->distance[0], 7);
}

}  // namespace
}  // namespace mitpar::learner

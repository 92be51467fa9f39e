#include "learner/table_text_format.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace mitpar::learner {
namespace {

// Figure 2.5, as printed.
const char kFigure25[] =
    "3 2 5 0 5 -8 -9 -8 -12 0 0 0 0 0 0 4\n"
    "2 4 0 5 2 9 10 8 14 4 6 8 6 5 4 101\n"
    "2 3 0 5 2 10 7 11 10 9 8 7 5 3 9 42\n"
    "3 2 5 0 4 -16 -7 -12 -11 -9 -8 -11 -10 -18 -24 11\n"
    "3 1 5 0 3 -18 -16 -16 -15 -16 -14 -12 -10 -19 -17 108\n"
    "3 2 5 0 3 -20 -17 -20 -17 -16 -17 -18 -17 -22 -21 36\n"
    "2 4 0 5 1 3 6 4 3 5 5 8 6 4 4 53\n"
    "1 4 0 5 1 6 5 10 7 8 7 6 3 0 0 8\n"
    "1 5 0 5 2 11 9 11 13 15 14 12 10 13 12 11\n"
    "3 2 3 2 0 -2 1 1 1 1 1 3 2 1 -2 34\n"
    "3 2 3 2 3 -7 -9 -7 -12 -9 0 0 0 0 0 5\n"
    "3 2 5 1 0 -1 -2 -1 -1 -1 -1 -1 -1 -1 -1 19\n"
    "3 2 4 1 3 -4 -4 -7 -6 -8 -7 -10 -8 -4 -15 15\n";

// Figure 4.6 (Test2 and Test3), its state and distance columns: the flexible range gives
// indices 7 and -2.
const char kFigure46[] =
    "3 2 5 0 2 -5 -12 -3 -5 -3 -7 -6 -16 -14 -7 45\n"
    "3 2 5 0 2 -4 -9 -6 -6 -5 -6 -5 -4 -6 -5 19\n"
    "3 2 7 -2 2 -13 -11 -9 -12 -11 -13 -11 -9 -11 -11 37\n";

std::string round_trip(const std::string& text, StateTable& table) {
    const TextResult p = parse_table_text(text.data(), text.size(), table);
    EXPECT_EQ(p.status, TextStatus::kOk) << text_status_name(p.status) << " line " << p.line;
    std::string out(text.size() + 64, '\0');
    const TextResult d = dump_table_text(table, out.data(), out.size());
    EXPECT_EQ(d.status, TextStatus::kOk);
    out.resize(d.bytes);
    return out;
}

TEST(TableTextFormat, Figure25RoundTripsByteIdentical) {
    FixedStateTable<32> table;
    EXPECT_EQ(round_trip(kFigure25, table), kFigure25);
    ASSERT_EQ(table.size(), 13u);
    EXPECT_EQ(table.at(1).visits, 101u);
    EXPECT_EQ(table.at(3).distance[9], -24);
}

TEST(TableTextFormat, Figure46RoundTripsByteIdentical) {
    // Test2 and Test3 used different tables: the first row is the same state as the second.
    FixedStateTable<8> test2, test3;
    const std::string text(kFigure46);
    const std::size_t first = text.find('\n') + 1;
    EXPECT_EQ(round_trip(text.substr(0, first), test2), text.substr(0, first));
    EXPECT_EQ(round_trip(text.substr(first), test3), text.substr(first));
    EXPECT_EQ(test3.at(1).key.index[2], 7);
    EXPECT_EQ(test3.at(1).key.index[3], -2);
}

TEST(TableTextFormat, TabsAndCarriageReturnsAreAccepted) {
    FixedStateTable<8> table;
    const std::string tabbed =
        "3 2 7 -2 2\t-13\t-11\t-9\t-12\t-11\t-13\t-11\t-9\t-11\t-11\t37\r\n\n";
    EXPECT_EQ(round_trip(tabbed, table), "3 2 7 -2 2 -13 -11 -9 -12 -11 -13 -11 -9 -11 -11 37\n");
}

TEST(TableTextFormat, SevenIndexRows) {
    FixedStateTable<8> table;
    const std::string row = "3 0 2 5 1 0 4 1 2 3 4 5 6 7 8 9 10 12\n";
    EXPECT_EQ(round_trip(row, table), row);
    EXPECT_EQ(table.at(0).key.count, 7);
}

TEST(TableTextFormat, ErrorsNameTheLineAndLeaveTheTableAlone) {
    FixedStateTable<8> table;
    const std::string good = "1 1 1 1 1 1 0 0 0 0 0 0 0 0 0 1\n";
    ASSERT_EQ(parse_table_text(good.data(), good.size(), table).status, TextStatus::kOk);

    struct Case {
        std::string text;
        TextStatus status;
        std::uint32_t line;
    };
    const Case cases[] = {
        {"2 2 2 2 2 1 0 0 0 0 0 0 0 0 0 1\n3 3 3 3 x 1 0 0 0 0 0 0 0 0 0 1\n",
         TextStatus::kBadNumber, 2},
        {"2 2 2 2 2 1 0 0 0 0 0 0 0 0 1\n", TextStatus::kWrongFieldCount, 1},
        {"2 2 2 2 2 1 0 0 0 0 0 0 0 0 0 0\n", TextStatus::kZeroVisits, 1},
        {"2 2 2 2 2 1 0 0 0 0 0 0 0 0 0 1\n1 1 1 1 1 1 0 0 0 0 0 0 0 0 0 1\n",
         TextStatus::kDuplicateState, 2},
        {"2 2 2 0 1 0 4 1 2 3 4 5 6 7 8 9 10 12\n", TextStatus::kMixedDimension, 1},
        {"2 2 2 2 40000 1 0 0 0 0 0 0 0 0 0 1\n", TextStatus::kBadNumber, 1},
        {"2 2 2 2 2 1 0 0 0 0 0 0 0 0 0 -1\n", TextStatus::kBadNumber, 1},
    };
    for (const Case& c : cases) {
        const TextResult r = parse_table_text(c.text.data(), c.text.size(), table);
        EXPECT_EQ(r.status, c.status) << c.text;
        EXPECT_EQ(r.line, c.line) << c.text;
        EXPECT_EQ(table.size(), 1u) << c.text;
    }
}

TEST(TableTextFormat, FullTableIsReportedAndRolledBack) {
    FixedStateTable<12> table;
    const TextResult r = parse_table_text(kFigure25, sizeof kFigure25 - 1, table);
    EXPECT_EQ(r.status, TextStatus::kTableFull);
    EXPECT_EQ(r.line, 13u);
    EXPECT_EQ(table.size(), 0u);
}

TEST(TableTextFormat, DumpStopsAtTheLastWholeRow) {
    FixedStateTable<32> table;
    ASSERT_EQ(parse_table_text(kFigure25, sizeof kFigure25 - 1, table).status, TextStatus::kOk);
    char buf[60];
    const TextResult r = dump_table_text(table, buf, sizeof buf);
    EXPECT_EQ(r.status, TextStatus::kBufferTooSmall);
    EXPECT_EQ(std::string(buf, r.bytes), "3 2 5 0 5 -8 -9 -8 -12 0 0 0 0 0 0 4\n");
}

}  // namespace
}  // namespace mitpar::learner

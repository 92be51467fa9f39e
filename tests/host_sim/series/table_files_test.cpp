// Figure 2.5 text <-> the learner's binary table, and the errors with line numbers.
#include "host_sim/series/table_files.hpp"

#include <gtest/gtest.h>

#include "learner/table_binary_format.hpp"
#include "learner/table_text_format.hpp"

namespace mitpar::series {
namespace {

// Three rows of Figure 2.5 and a 3-index (Test5) table.
const std::string kFive =
    "3 2 5 0 5 -8 -9 -8 -12 0 0 0 0 0 0 4\n"
    "2 4 0 5 2 9 10 8 14 4 6 8 6 5 4 101\n"
    "1 4 0 5 1 6 5 10 7 8 7 6 3 0 0 8\n";

TEST(TableFiles, TextBinaryTextRoundTrip) {
    const std::vector<std::uint8_t> binary = text_to_binary(kFive, "t.txt");
    EXPECT_EQ(binary.size(), learner::kTableBinaryHeader + 3 * learner::kTableBinaryEntry + 4);
    EXPECT_EQ(binary_to_text(binary, "t.bin"), kFive);
}

TEST(TableFiles, EmptyTable) {
    EXPECT_EQ(binary_to_text(text_to_binary("", "e.txt"), "e.bin"), "");
}

TEST(TableFiles, TextErrorsNameTheLine) {
    const std::string bad_count = kFive + "\n3 2 5 0 5 1 2 3\n";
    try {
        text_to_binary(bad_count, "t.txt");
        FAIL() << "no throw";
    } catch (const TableFileError& e) {
        EXPECT_EQ(std::string(e.what()), "t.txt:5: " + std::string(learner::text_status_name(
                                                           learner::TextStatus::kWrongFieldCount)));
    }
    try {
        text_to_binary("3 2 5 0 5 -8 -9 -8 -12 0 0 0 0 0 0 4\n3 2 5 0 5 1 1 1 1 1 1 1 1 1 1 2\n",
                       "d.txt");
        FAIL() << "no throw";
    } catch (const TableFileError& e) {
        EXPECT_NE(std::string(e.what()).find("d.txt:2: "), std::string::npos) << e.what();
    }
}

TEST(TableFiles, BinaryErrorsNameTheProblem) {
    std::vector<std::uint8_t> binary = text_to_binary(kFive, "t.txt");
    binary[20] ^= 0x01;
    try {
        binary_to_text(binary, "t.bin");
        FAIL() << "no throw";
    } catch (const TableFileError& e) {
        EXPECT_EQ(
            std::string(e.what()),
            "t.bin: " + std::string(learner::binary_status_name(learner::BinaryStatus::kBadCrc)));
    }
    EXPECT_THROW(binary_to_text({'M', 'L'}, "short.bin"), TableFileError);
}

TEST(TableFiles, HostTableHoldsMoreThanTheBoards) {
    HostStateTable table(5000);
    EXPECT_EQ(table.capacity(), 5000u);
    learner::StateEntry e;
    e.key.count = 3;
    e.visits = 1;
    for (int i = 0; i < 5000; ++i) {
        e.key.index[0] = static_cast<std::int16_t>(i);
        ASSERT_EQ(table.insert_entry(e), learner::TableStatus::kOk);
    }
    EXPECT_TRUE(table.full());
}

}  // namespace
}  // namespace mitpar::series

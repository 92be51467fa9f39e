// Seed lists: ranges, lists, and the errors that name the bad part.
#include "host_sim/sweep/seed_list.hpp"

#include <gtest/gtest.h>

#include "host_sim/sweep/sweep_error.hpp"

namespace mitpar::sweep {
namespace {

using Seeds = std::vector<std::uint64_t>;

std::string error_of(const std::string& text) {
    try {
        parse_seed_list(text, "--seeds");
    } catch (const SweepError& e) {
        return e.what();
    }
    return "no error";
}

TEST(SeedList, RangesAndSingleSeedsInTheOrderWritten) {
    EXPECT_EQ(parse_seed_list("1-10", "--seeds"), (Seeds{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
    EXPECT_EQ(parse_seed_list("7", "--seeds"), (Seeds{7}));
    EXPECT_EQ(parse_seed_list("20-22, 3,0", "--seeds"), (Seeds{20, 21, 22, 3, 0}));
    EXPECT_EQ(parse_seed_list("5-5", "--seeds"), (Seeds{5}));
    EXPECT_EQ(parse_seed_list("9007199254740992", "--seeds"), (Seeds{kMaxSeed}));
}

TEST(SeedList, MalformedListsNameThePart) {
    EXPECT_EQ(error_of("1-x"),
              "--seeds '1-x': 'x' is not a seed (an integer in [0, 9007199254740992])");
    EXPECT_EQ(error_of("a-3"),
              "--seeds 'a-3': 'a-3' is not a seed (an integer in [0, 9007199254740992])");
    EXPECT_EQ(error_of("10-1"),
              "--seeds '10-1': '10-1' runs backwards: expected FIRST-LAST with FIRST <= LAST");
    EXPECT_EQ(error_of("1,,2"), "--seeds '1,,2': '' is empty: expected SEED or FIRST-LAST");
    EXPECT_EQ(error_of(""), "--seeds '': '' is empty: expected SEED or FIRST-LAST");
    EXPECT_EQ(error_of("-3"),
              "--seeds '-3': '-3' is not a seed (an integer in [0, 9007199254740992])");
    EXPECT_EQ(error_of("1-3,2"), "--seeds '1-3,2': '2' repeats seed 2");
    EXPECT_EQ(error_of("9007199254740993"),
              "--seeds '9007199254740993': '9007199254740993' is not a seed (an integer in [0, "
              "9007199254740992])");
    EXPECT_EQ(error_of("0-10000"), "--seeds '0-10000': '0-10000' makes more than 10000 seeds");
}

TEST(SeedList, WrittenBackWithRuns) {
    EXPECT_EQ(seed_list_text({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}), "1-10");
    EXPECT_EQ(seed_list_text({1, 2, 3, 7, 9, 10}), "1-3,7,9-10");
    EXPECT_EQ(seed_list_text({4}), "4");
    EXPECT_EQ(seed_list_text({}), "");
}

}  // namespace
}  // namespace mitpar::sweep

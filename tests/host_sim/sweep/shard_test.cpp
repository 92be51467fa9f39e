// Shards: every series of a grid in exactly one, K/N and Slurm array tasks, and the errors.
#include "host_sim/sweep/shard.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "host_sim/sweep/sweep_error.hpp"
#include "tests/host_sim/sweep/fake_environment.hpp"

namespace mitpar::sweep {
namespace {

using testing::environment;

template <typename F>
std::string error_of(const F& f) {
    try {
        f();
    } catch (const SweepError& e) {
        return e.what();
    }
    return "no error";
}

TEST(Shard, EverySeriesInExactlyOneShard) {
    for (std::uint32_t n : {1u, 2u, 3u, 4u, 7u, 90u, 200u}) {
        std::vector<std::uint32_t> owners(90, 0);
        std::vector<std::size_t> sizes(n, 0);
        for (std::uint32_t k = 1; k <= n; ++k) {
            for (std::size_t i = 0; i < owners.size(); ++i) {
                if (Shard{k, n}.owns(i)) {
                    ++owners[i];
                    ++sizes[k - 1];
                }
            }
        }
        for (std::size_t i = 0; i < owners.size(); ++i) {
            EXPECT_EQ(owners[i], 1u) << "series " << i << " of 90 in " << n << " shards";
        }
        // Shares differ by at most one series.
        const auto [low, high] = std::minmax_element(sizes.begin(), sizes.end());
        EXPECT_LE(*high - *low, 1u) << n << " shards";
    }
}

TEST(Shard, ParsesKOfN) {
    const Shard s = parse_shard("2/4");
    EXPECT_EQ(s.index, 2u);
    EXPECT_EQ(s.count, 4u);
    EXPECT_EQ(s.text(), "2/4");
    EXPECT_TRUE(s.owns(1));
    EXPECT_TRUE(s.owns(5));
    EXPECT_FALSE(s.owns(2));
}

TEST(Shard, BadShardsNameTheText) {
    EXPECT_EQ(error_of([] { parse_shard("2"); }),
              "--shard '2': expected K/N (shard K of N, 1 <= K <= N), such as 2/4");
    EXPECT_EQ(error_of([] { parse_shard("a/4"); }),
              "--shard 'a/4': K and N must be whole numbers (K/N, such as 2/4)");
    EXPECT_EQ(error_of([] { parse_shard("-1/4"); }),
              "--shard '-1/4': K and N must be whole numbers (K/N, such as 2/4)");
    EXPECT_EQ(error_of([] { parse_shard("5/4"); }), "--shard '5/4': K must be in 1..4");
    EXPECT_EQ(error_of([] { parse_shard("0/4"); }), "--shard '0/4': K must be in 1..4");
    EXPECT_EQ(error_of([] { parse_shard("1/0"); }),
              "--shard '1/0': K must be in 1..N, N at least 1");
}

TEST(Shard, FromASlurmArrayTask) {
    EXPECT_FALSE(shard_from_environment(environment({})));
    const auto task = [](const char* id, const char* min, const char* count, const char* step) {
        std::map<std::string, std::string> vars{{"SLURM_ARRAY_TASK_ID", id},
                                                {"SLURM_ARRAY_TASK_MIN", min},
                                                {"SLURM_ARRAY_TASK_COUNT", count}};
        if (step != nullptr) {
            vars["SLURM_ARRAY_TASK_STEP"] = step;
        }
        return shard_from_environment(environment(vars));
    };
    EXPECT_EQ(task("1", "1", "4", "1")->text(), "1/4");  // --array=1-4
    EXPECT_EQ(task("4", "1", "4", nullptr)->text(), "4/4");
    EXPECT_EQ(task("0", "0", "4", "1")->text(), "1/4");  // --array=0-3
    EXPECT_EQ(task("3", "0", "4", "1")->text(), "4/4");
    EXPECT_EQ(task("20", "10", "3", "5")->text(), "3/3");  // --array=10-20:5
}

TEST(Shard, BadSlurmVariablesAreNamed) {
    EXPECT_EQ(error_of([] {
                  shard_from_environment(environment({{"SLURM_ARRAY_TASK_ID", "2"}}));
              }),
              "SLURM_ARRAY_TASK_ID is set (2) but SLURM_ARRAY_TASK_COUNT is not; give the shard "
              "with --shard K/N");
    EXPECT_EQ(error_of([] {
                  shard_from_environment(environment({{"SLURM_ARRAY_TASK_ID", "x"},
                                                      {"SLURM_ARRAY_TASK_COUNT", "4"},
                                                      {"SLURM_ARRAY_TASK_MIN", "1"}}));
              }),
              "SLURM_ARRAY_TASK_ID='x' is not a whole number");
    EXPECT_EQ(error_of([] {
                  shard_from_environment(environment({{"SLURM_ARRAY_TASK_ID", "5"},
                                                      {"SLURM_ARRAY_TASK_COUNT", "4"},
                                                      {"SLURM_ARRAY_TASK_MIN", "1"}}));
              }),
              "SLURM_ARRAY_TASK_ID=5 is not one of the 4 tasks from SLURM_ARRAY_TASK_MIN=1 in "
              "steps of SLURM_ARRAY_TASK_STEP=1; give the shard with --shard K/N");
}

}  // namespace
}  // namespace mitpar::sweep

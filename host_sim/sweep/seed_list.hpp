#pragma once
// Seed lists as a sweep takes them: "1-10", "3", "1-5,8,20-22" (ranges inclusive, in the
// order written). Every seed is an integer in [0, 2^53] (what a TOML number holds, as a
// run config's `seed`), none twice, at most kMaxSeeds in all.

#include <cstdint>
#include <string>
#include <vector>

namespace mitpar::sweep {

inline constexpr std::uint64_t kMaxSeed = std::uint64_t{1} << 53;
inline constexpr std::size_t kMaxSeeds = 10000;

// Throws SweepError naming `what` (e.g. "--seeds"), the list and the bad part.
std::vector<std::uint64_t> parse_seed_list(const std::string& text, const std::string& what);

// The list written back compactly, runs of consecutive seeds as ranges: "1-10,15".
std::string seed_list_text(const std::vector<std::uint64_t>& seeds);

}  // namespace mitpar::sweep

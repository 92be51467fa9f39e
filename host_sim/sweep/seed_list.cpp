#include "host_sim/sweep/seed_list.hpp"

#include <optional>
#include <set>

#include "host_sim/sweep/flag_text.hpp"
#include "host_sim/sweep/sweep_error.hpp"

namespace mitpar::sweep {
namespace {

std::optional<std::uint64_t> seed_of(const std::string& text) {
    const std::optional<std::uint64_t> v = whole_number(text);
    return v && *v <= kMaxSeed ? v : std::nullopt;
}

}  // namespace

std::vector<std::uint64_t> parse_seed_list(const std::string& text, const std::string& what) {
    const auto bad = [&](const std::string& part, const std::string& why) {
        return SweepError(what + " '" + text + "': '" + part + "' " + why);
    };
    constexpr const char* kSeedRule = "is not a seed (an integer in [0, 9007199254740992])";
    std::vector<std::uint64_t> seeds;
    std::set<std::uint64_t> seen;
    for (const std::string& part : split_list(text)) {
        const std::size_t dash = part.find('-');
        const std::string low_text = trimmed(part.substr(0, dash));
        const std::optional<std::uint64_t> low = seed_of(low_text);
        if (!low) {
            throw bad(part.empty() ? low_text : part,
                      part.empty() ? "is empty: expected SEED or FIRST-LAST" : kSeedRule);
        }
        std::uint64_t high = *low;
        if (dash != std::string::npos) {
            const std::string high_text = trimmed(part.substr(dash + 1));
            const std::optional<std::uint64_t> h = seed_of(high_text);
            if (!h) {
                throw bad(high_text, kSeedRule);
            }
            if (*h < *low) {
                throw bad(part, "runs backwards: expected FIRST-LAST with FIRST <= LAST");
            }
            high = *h;
        }
        if (high - *low >= kMaxSeeds - seeds.size()) {
            throw bad(part, "makes more than " + std::to_string(kMaxSeeds) + " seeds");
        }
        for (std::uint64_t s = *low;; ++s) {
            if (!seen.insert(s).second) {
                throw bad(part, "repeats seed " + std::to_string(s));
            }
            seeds.push_back(s);
            if (s == high) {
                break;
            }
        }
    }
    return seeds;
}

std::string seed_list_text(const std::vector<std::uint64_t>& seeds) {
    std::string out;
    for (std::size_t i = 0; i < seeds.size();) {
        std::size_t j = i;
        while (j + 1 < seeds.size() && seeds[j + 1] == seeds[j] + 1) {
            ++j;
        }
        out += (out.empty() ? "" : ",") + std::to_string(seeds[i]);
        if (j > i) {
            out += "-" + std::to_string(seeds[j]);
        }
        i = j + 1;
    }
    return out;
}

}  // namespace mitpar::sweep

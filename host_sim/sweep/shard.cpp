#include "host_sim/sweep/shard.hpp"

#include <limits>

#include "host_sim/sweep/flag_text.hpp"
#include "host_sim/sweep/sweep_error.hpp"

namespace mitpar::sweep {
namespace {

constexpr std::uint64_t kMaxShards = std::numeric_limits<std::uint32_t>::max();

}  // namespace

Shard parse_shard(const std::string& text) {
    const std::string at = "--shard '" + text + "'";
    const std::size_t slash = text.find('/');
    if (slash == std::string::npos) {
        throw SweepError(at + ": expected K/N (shard K of N, 1 <= K <= N), such as 2/4");
    }
    const auto k = whole_number(text.substr(0, slash));
    const auto n = whole_number(text.substr(slash + 1));
    if (!k || !n) {
        throw SweepError(at + ": K and N must be whole numbers (K/N, such as 2/4)");
    }
    if (*n == 0 || *n > kMaxShards || *k == 0 || *k > *n) {
        throw SweepError(at + ": K must be in 1.." +
                         (*n == 0 ? "N, N at least 1" : std::to_string(*n)));
    }
    return {static_cast<std::uint32_t>(*k), static_cast<std::uint32_t>(*n)};
}

std::optional<Shard> shard_from_environment(const Environment& getenv) {
    const char* id_text = getenv("SLURM_ARRAY_TASK_ID");
    if (id_text == nullptr) {
        return std::nullopt;
    }
    const auto value = [&](const char* name, const char* fallback) -> std::uint64_t {
        const char* text = getenv(name);
        if (text == nullptr && fallback == nullptr) {
            throw SweepError(std::string("SLURM_ARRAY_TASK_ID is set (") + id_text + ") but " +
                             name + " is not; give the shard with --shard K/N");
        }
        const std::string shown = text != nullptr ? text : fallback;
        const auto v = whole_number(shown);
        if (!v) {
            throw SweepError(std::string(name) + "='" + shown + "' is not a whole number");
        }
        return *v;
    };
    const std::uint64_t id = value("SLURM_ARRAY_TASK_ID", nullptr);
    const std::uint64_t count = value("SLURM_ARRAY_TASK_COUNT", nullptr);
    const std::uint64_t min = value("SLURM_ARRAY_TASK_MIN", nullptr);
    const std::uint64_t step = value("SLURM_ARRAY_TASK_STEP", "1");
    if (count == 0 || count > kMaxShards || step == 0 || id < min || (id - min) % step != 0 ||
        (id - min) / step >= count) {
        throw SweepError("SLURM_ARRAY_TASK_ID=" + std::to_string(id) + " is not one of the " +
                         std::to_string(count) +
                         " tasks from SLURM_ARRAY_TASK_MIN=" + std::to_string(min) +
                         " in steps of SLURM_ARRAY_TASK_STEP=" + std::to_string(step) +
                         "; give the shard with --shard K/N");
    }
    return Shard{static_cast<std::uint32_t>((id - min) / step + 1),
                 static_cast<std::uint32_t>(count)};
}

}  // namespace mitpar::sweep

#pragma once
// A sweep split over N runs (`--shard K/N`, K from 1): the grid's series i belongs to shard
// (i mod N) + 1, so every series is in exactly one shard and each shard gets a share of
// every experiment. A Slurm job array gives each task its shard through its environment:
// K is the task's place in the array (SLURM_ARRAY_TASK_ID, from SLURM_ARRAY_TASK_MIN in
// steps of SLURM_ARRAY_TASK_STEP, 1 if unset), N is SLURM_ARRAY_TASK_COUNT.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace mitpar::sweep {

struct Shard {
    std::uint32_t index = 1;  // K, 1..count
    std::uint32_t count = 1;  // N
    bool owns(std::size_t grid_index) const { return grid_index % count == index - 1; }
    std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// "K/N". Throws SweepError naming the text.
Shard parse_shard(const std::string& text);

// The shard of a Slurm array task; none outside one (no SLURM_ARRAY_TASK_ID). Throws
// SweepError naming the variables if they do not make a shard. `getenv` is std::getenv
// but for the tests.
using Environment = std::function<const char*(const char*)>;
std::optional<Shard> shard_from_environment(const Environment& getenv);

}  // namespace mitpar::sweep

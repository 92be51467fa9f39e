#pragma once
// Runs a shard of a sweep's grid into its folders under `out`: a series whose folder holds
// its completion marker is skipped, one whose folder has no marker (a run that did not
// finish) is emptied and run again, and `jobs` series run at once, each in a process of
// its own (process_pool.hpp). Each series' work (the runner, its files) is `run_series`;
// when it returns true its child writes the marker, last. Progress, one line each, on
// `progress`:
//
//   sweep: shard 2/4: 10 of 40 series, 3 complete already, 7 to run, 2 at a time
//   sweep: [1/7] basic_seed5 done (5.1 s)
//   sweep: [2/7] bold-move_seed1 FAILED, exit 1 (0.3 s)
//   sweep: shard 2/4: 6 run, 3 skipped, 1 failed in 36.4 s

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <vector>

#include "host_sim/sweep/shard.hpp"
#include "host_sim/sweep/sweep_grid.hpp"

namespace mitpar::sweep {

struct SweepRunOptions {
    std::filesystem::path out;
    Shard shard;
    unsigned jobs = 1;
};

// True when every file of the series is in `folder`. Runs in the series' own process.
using SeriesAction = std::function<bool(const SweepPoint&, const std::filesystem::path& folder)>;

struct SweepTally {
    std::size_t in_shard = 0;
    std::size_t skipped = 0;  // complete already
    std::size_t run = 0;
    std::size_t failed = 0;
};

// Throws SweepError before running anything if a folder of the shard holds the marker of
// another series (a different sweep into the same --out), or cannot be emptied.
SweepTally run_sweep(const std::vector<SweepPoint>& grid, const SweepRunOptions& options,
                     const SeriesAction& run_series, std::ostream& progress);

}  // namespace mitpar::sweep

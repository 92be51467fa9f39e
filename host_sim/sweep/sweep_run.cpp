#include "host_sim/sweep/sweep_run.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>

#include "host_sim/sweep/process_pool.hpp"
#include "host_sim/sweep/series_folder.hpp"
#include "host_sim/sweep/sweep_error.hpp"

namespace mitpar::sweep {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string one_decimal(double v) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.1f", v);
    return text;
}

}  // namespace

SweepTally run_sweep(const std::vector<SweepPoint>& grid, const SweepRunOptions& options,
                     const SeriesAction& run_series, std::ostream& progress) {
    const auto started = Clock::now();
    SweepTally tally;
    std::vector<const SweepPoint*> to_run;
    for (const SweepPoint& point : grid) {
        if (!options.shard.owns(point.index)) {
            continue;
        }
        ++tally.in_shard;
        const fs::path folder = options.out / point.folder;
        switch (folder_state(folder, point)) {
            case FolderState::kComplete:
                ++tally.skipped;
                break;
            case FolderState::kOtherSeries:
                throw SweepError((folder / kCompleteMarker).string() +
                                 ": the folder holds a finished series with other parameters "
                                 "or settings than this sweep's " +
                                 point.folder + "; give another --out (or remove the folder)");
            case FolderState::kPartial:
            case FolderState::kAbsent:
                to_run.push_back(&point);
                break;
        }
    }
    for (const SweepPoint* point : to_run) {
        std::error_code ec;
        fs::remove_all(options.out / point->folder, ec);
        if (ec) {
            throw SweepError((options.out / point->folder).string() + ": cannot empty (" +
                             ec.message() + ")");
        }
    }
    const std::string who = "sweep: shard " + options.shard.text();
    progress << who << ": " << tally.in_shard << " of " << grid.size() << " series, "
             << tally.skipped << " complete already, " << to_run.size() << " to run, "
             << options.jobs << " at a time\n"
             << std::flush;

    std::map<std::size_t, Clock::time_point> begun;
    std::size_t ended = 0;
    const auto task = [&](std::size_t i) {
        const SweepPoint& point = *to_run[i];
        const fs::path folder = options.out / point.folder;
        if (!run_series(point, folder)) {
            return 1;
        }
        mark_complete(folder, point);
        return 0;
    };
    const auto on_start = [&](std::size_t i) { begun[i] = Clock::now(); };
    const auto on_end = [&](std::size_t i, int status) {
        progress << "sweep: [" << ++ended << "/" << to_run.size() << "] " << to_run[i]->folder
                 << (status == 0 ? " done" : " FAILED, exit " + std::to_string(status)) << " ("
                 << one_decimal(seconds_since(begun[i])) << " s)\n"
                 << std::flush;
    };
    tally.failed = run_in_processes(to_run.size(), options.jobs, task, on_start, on_end);
    tally.run = to_run.size() - tally.failed;
    progress << who << ": " << tally.run << " run, " << tally.skipped << " skipped, "
             << tally.failed << " failed in " << one_decimal(seconds_since(started)) << " s\n"
             << std::flush;
    return tally;
}

}  // namespace mitpar::sweep

// Running a shard of a grid: complete series skipped, partial ones emptied and run again,
// jobs at once in their own processes, failures counted, a folder of another series refused.
#include "host_sim/sweep/sweep_run.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "host_sim/sweep/series_folder.hpp"
#include "host_sim/sweep/sweep_error.hpp"
#include "tests/host_sim/sweep/hand_made_sweep.hpp"

namespace mitpar::sweep {
namespace {

namespace fs = std::filesystem;

std::vector<SweepPoint> grid_of(std::size_t n) {
    std::vector<SweepPoint> grid;
    for (std::size_t i = 0; i < n; ++i) {
        grid.push_back(testing::point("basic", i + 1));
        grid.back().index = i;
    }
    return grid;
}

// The series' work: leaves "ran" (the series' process id) in its folder. Series with seed
// `failing` fail.
SeriesAction leave_a_file(std::uint64_t failing = 0) {
    return [failing](const SweepPoint& p, const fs::path& folder) {
        fs::create_directories(folder);
        std::ofstream(folder / "ran") << ::getpid();
        return p.parameters.seed != failing;
    };
}

TEST(SweepRun, RunsEverySeriesOfItsShardAndMarksThem) {
    const fs::path dir = testing::fresh_dir("run_shard");
    const std::vector<SweepPoint> grid = grid_of(10);
    std::ostringstream progress;
    const SweepTally t = run_sweep(grid, {dir, {2, 3}, 2}, leave_a_file(), progress);
    EXPECT_EQ(t.in_shard, 3u);  // indices 1, 4, 7
    EXPECT_EQ(t.run, 3u);
    EXPECT_EQ(t.failed, 0u);
    for (const SweepPoint& p : grid) {
        const bool mine = p.index % 3 == 1;
        EXPECT_EQ(fs::exists(dir / p.folder / "ran"), mine) << p.folder;
        EXPECT_EQ(folder_state(dir / p.folder, p) == FolderState::kComplete, mine) << p.folder;
    }
    // Each series ran in a process of its own.
    std::string pid;
    std::ifstream(dir / grid[1].folder / "ran") >> pid;
    EXPECT_NE(pid, std::to_string(::getpid()));
    EXPECT_NE(progress.str().find("sweep: shard 2/3: 3 of 10 series, 0 complete already, 3 to "
                                  "run, 2 at a time\n"),
              std::string::npos)
        << progress.str();
    EXPECT_NE(progress.str().find("sweep: shard 2/3: 3 run, 0 skipped, 0 failed in "),
              std::string::npos)
        << progress.str();
    fs::remove_all(dir);
}

TEST(SweepRun, ResumesCompleteSkippedPartialRunAgain) {
    const fs::path dir = testing::fresh_dir("run_resume");
    const std::vector<SweepPoint> grid = grid_of(3);
    // seed 1 complete, seed 2 killed half-way (files, no marker), seed 3 never started.
    fs::create_directories(dir / grid[0].folder);
    mark_complete(dir / grid[0].folder, grid[0]);
    fs::create_directories(dir / grid[1].folder);
    std::ofstream(dir / grid[1].folder / "assemblies.csv") << "half a series\n";
    std::ostringstream progress;
    const SweepTally t = run_sweep(grid, {dir, {}, 1}, leave_a_file(), progress);
    EXPECT_EQ(t.skipped, 1u);
    EXPECT_EQ(t.run, 2u);
    EXPECT_FALSE(fs::exists(dir / grid[0].folder / "ran"));
    EXPECT_TRUE(fs::exists(dir / grid[1].folder / "ran"));
    EXPECT_FALSE(fs::exists(dir / grid[1].folder / "assemblies.csv"));  // emptied first
    EXPECT_TRUE(fs::exists(dir / grid[2].folder / "ran"));
    for (const SweepPoint& p : grid) {
        EXPECT_EQ(folder_state(dir / p.folder, p), FolderState::kComplete) << p.folder;
    }
    // Run again: nothing to do.
    fs::remove(dir / grid[1].folder / "ran");
    const SweepTally again = run_sweep(grid, {dir, {}, 2}, leave_a_file(), progress);
    EXPECT_EQ(again.skipped, 3u);
    EXPECT_EQ(again.run, 0u);
    EXPECT_FALSE(fs::exists(dir / grid[1].folder / "ran"));
    fs::remove_all(dir);
}

TEST(SweepRun, AFailedSeriesHasNoMarkerAndIsCounted) {
    const fs::path dir = testing::fresh_dir("run_fail");
    const std::vector<SweepPoint> grid = grid_of(4);
    std::ostringstream progress;
    const SweepTally t = run_sweep(grid, {dir, {}, 2}, leave_a_file(3), progress);
    EXPECT_EQ(t.failed, 1u);
    EXPECT_EQ(t.run, 3u);
    EXPECT_EQ(folder_state(dir / grid[2].folder, grid[2]), FolderState::kPartial);
    EXPECT_NE(progress.str().find("] basic_seed3 FAILED, exit 1 ("), std::string::npos)
        << progress.str();
    fs::remove_all(dir);
}

TEST(SweepRun, RefusesAFolderOfAnotherSeriesBeforeRunningAny) {
    const fs::path dir = testing::fresh_dir("run_other");
    const std::vector<SweepPoint> grid = grid_of(2);
    SweepPoint other = grid[1];
    other.parameters.assemblies = 60;
    fs::create_directories(dir / other.folder);
    mark_complete(dir / other.folder, other);
    std::ostringstream progress;
    try {
        run_sweep(grid, {dir, {}, 1}, leave_a_file(), progress);
        FAIL() << "no error";
    } catch (const SweepError& e) {
        EXPECT_EQ(std::string(e.what()),
                  (dir / "basic_seed2" / "complete.json").string() +
                      ": the folder holds a finished series with other parameters or settings "
                      "than this sweep's basic_seed2; give another --out (or remove the folder)");
    }
    EXPECT_FALSE(fs::exists(dir / grid[0].folder));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace mitpar::sweep

// A series folder's state from its completion marker, and the marker as merge reads it.
#include "host_sim/sweep/series_folder.hpp"

#include <gtest/gtest.h>

#include "host_sim/sweep/sweep_error.hpp"
#include "tests/host_sim/sweep/hand_made_sweep.hpp"

namespace mitpar::sweep {
namespace {

namespace fs = std::filesystem;

TEST(SeriesFolder, AbsentPartialCompleteOrAnotherSeries) {
    const fs::path dir = testing::fresh_dir("folder_state");
    const SweepPoint p = testing::point("basic", 3, {{"learner.force_limit", "2.5"}});
    const fs::path folder = dir / p.folder;
    EXPECT_EQ(folder_state(folder, p), FolderState::kAbsent);
    fs::create_directories(folder);
    std::ofstream(folder / "assemblies.csv") << "number\n";
    EXPECT_EQ(folder_state(folder, p), FolderState::kPartial);
    mark_complete(folder, p);
    EXPECT_EQ(folder_state(folder, p), FolderState::kComplete);
    EXPECT_FALSE(fs::exists(folder / "complete.json.tmp"));

    SweepPoint longer = p;
    longer.parameters.assemblies = 200;
    EXPECT_EQ(folder_state(folder, longer), FolderState::kOtherSeries);
    SweepPoint changed = p;
    changed.settings += "[learner]\nincrement_x = 0.03\n";
    EXPECT_EQ(folder_state(folder, changed), FolderState::kOtherSeries);
    fs::remove_all(dir);
}

TEST(SeriesFolder, TheMarkerRecordsTheParameters) {
    const fs::path dir = testing::fresh_dir("marker");
    const SweepPoint p = testing::point(
        "hysteresis", 12, {{"learner.force_limit", "2.5"}, {"learner.increment_x", "0.01"}}, 40);
    mark_complete(dir, p);
    EXPECT_EQ(read_marker(dir / kCompleteMarker), p.parameters);
    std::ofstream(dir / "bad.json") << "{\"experiment\": 3}";
    try {
        read_marker(dir / "bad.json");
        FAIL() << "no error";
    } catch (const SweepError& e) {
        EXPECT_NE(std::string(e.what()).find("bad.json: not a sweep's completion marker"),
                  std::string::npos)
            << e.what();
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace mitpar::sweep

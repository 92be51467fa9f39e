#pragma once
// A sweep series' folder and its completion marker, complete.json: written last, after
// every output file, through a temporary file renamed into place, so a folder with the
// marker holds a whole series and a folder without it is a series to run again (a sweep
// that was killed resumes). The marker records what the series is (SeriesParameters and
// its settings), for `merge` and to tell a folder of another sweep from this one.

#include <filesystem>
#include <string>

#include "host_sim/sweep/sweep_grid.hpp"

namespace mitpar::sweep {

inline constexpr const char* kCompleteMarker = "complete.json";

enum class FolderState {
    kAbsent,       // no folder: run the series
    kPartial,      // a folder without the marker: a run that did not finish; run again
    kComplete,     // the marker of this series: skip
    kOtherSeries,  // the marker of a series with other parameters or settings
};

FolderState folder_state(const std::filesystem::path& folder, const SweepPoint& point);

// The marker's text for a series (JSON).
std::string marker_text(const SweepPoint& point);

// Writes the marker atomically. Throws SweepError naming the file it cannot write.
void mark_complete(const std::filesystem::path& folder, const SweepPoint& point);

// The parameters a marker records. Throws SweepError naming the file if it is not a marker.
SeriesParameters read_marker(const std::filesystem::path& marker);

}  // namespace mitpar::sweep

#pragma once
// What `merge` reads from a sweep's --out folder: every series folder with its completion
// marker (series_folder.hpp) and summary.json, in a fixed order (experiments in the
// experiment table's order, then overrides, numbers by value, then seeds), and the folders
// without a marker (series not finished, or not yet run by their shard).

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "host_sim/sweep/sweep_grid.hpp"

namespace mitpar::sweep {

struct MergedSeries {
    std::string folder;
    std::string group;
    SeriesParameters parameters;
    // summary.json's fields in its order, each as CSV text ("" for null).
    std::vector<std::pair<std::string, std::string>> fields;
    std::map<std::string, double> numbers;  // its numeric fields (booleans as 0/1)
    std::optional<double> number(const std::string& field) const;
};

struct SweepContents {
    std::vector<MergedSeries> series;
    std::vector<std::string> unfinished;  // folders without a marker
};

// Throws SweepError naming a marker or summary.json it cannot read.
SweepContents read_sweep(const std::filesystem::path& dir);

}  // namespace mitpar::sweep

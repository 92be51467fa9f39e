#include "host_sim/sweep/sweep_contents.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "host_sim/series/experiments.hpp"
#include "host_sim/sweep/series_folder.hpp"
#include "host_sim/sweep/sweep_error.hpp"

namespace mitpar::sweep {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::string csv_text(const Json& v) {
    if (v.is_null()) {
        return "";
    }
    return v.is_string() ? v.get<std::string>() : v.dump();
}

MergedSeries read_series(const fs::path& folder) {
    MergedSeries s;
    s.folder = folder.filename().string();
    s.parameters = read_marker(folder / kCompleteMarker);
    s.group = group_name(s.parameters.experiment, s.parameters.overrides);
    const fs::path summary = folder / "summary.json";
    std::ifstream in(summary);
    if (!in) {
        throw SweepError(summary.string() +
                         ": cannot read (the folder has its completion "
                         "marker, so the series wrote it)");
    }
    Json j;
    try {
        j = Json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw SweepError(summary.string() + ": not JSON (" + e.what() + ")");
    }
    if (!j.is_object()) {
        throw SweepError(summary.string() + ": expected a JSON object");
    }
    for (const auto& [key, value] : j.items()) {
        s.fields.emplace_back(key, csv_text(value));
        if (value.is_number()) {
            s.numbers[key] = value.get<double>();
        } else if (value.is_boolean()) {
            s.numbers[key] = value.get<bool>() ? 1.0 : 0.0;
        }
    }
    return s;
}

std::size_t experiment_rank(const std::string& name) {
    const std::vector<std::string> names = series::experiment_names();
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

// Numbers by value (2.5 before 10), other text as text.
bool value_less(const std::string& a, const std::string& b) {
    char* end_a = nullptr;
    char* end_b = nullptr;
    const double x = std::strtod(a.c_str(), &end_a);
    const double y = std::strtod(b.c_str(), &end_b);
    const bool numbers = !a.empty() && !b.empty() && *end_a == '\0' && *end_b == '\0';
    if (numbers && x != y) {
        return x < y;
    }
    return a < b;
}

bool series_less(const MergedSeries& a, const MergedSeries& b) {
    const SeriesParameters& p = a.parameters;
    const SeriesParameters& q = b.parameters;
    if (p.experiment != q.experiment) {
        const std::size_t rp = experiment_rank(p.experiment);
        const std::size_t rq = experiment_rank(q.experiment);
        return rp != rq ? rp < rq : p.experiment < q.experiment;
    }
    for (std::size_t i = 0; i < std::min(p.overrides.size(), q.overrides.size()); ++i) {
        if (p.overrides[i].first != q.overrides[i].first) {
            return p.overrides[i].first < q.overrides[i].first;
        }
        if (p.overrides[i].second != q.overrides[i].second) {
            return value_less(p.overrides[i].second, q.overrides[i].second);
        }
    }
    if (p.overrides.size() != q.overrides.size()) {
        return p.overrides.size() < q.overrides.size();
    }
    return p.seed != q.seed ? p.seed < q.seed : a.folder < b.folder;
}

}  // namespace

std::optional<double> MergedSeries::number(const std::string& field) const {
    const auto it = numbers.find(field);
    return it == numbers.end() ? std::nullopt : std::optional(it->second);
}

SweepContents read_sweep(const fs::path& dir) {
    std::error_code ec;
    fs::directory_iterator it(dir, ec);
    if (ec) {
        throw SweepError(dir.string() + ": cannot read the sweep folder (" + ec.message() + ")");
    }
    SweepContents contents;
    for (const fs::directory_entry& entry : it) {
        if (!entry.is_directory()) {
            continue;
        }
        if (fs::exists(entry.path() / kCompleteMarker)) {
            contents.series.push_back(read_series(entry.path()));
        } else {
            contents.unfinished.push_back(entry.path().filename().string());
        }
    }
    std::sort(contents.series.begin(), contents.series.end(), series_less);
    std::sort(contents.unfinished.begin(), contents.unfinished.end());
    return contents;
}

}  // namespace mitpar::sweep

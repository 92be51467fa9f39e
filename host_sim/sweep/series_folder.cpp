#include "host_sim/sweep/series_folder.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "host_sim/sweep/sweep_error.hpp"
#include "host_sim/sweep/text_file.hpp"

namespace mitpar::sweep {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::string file_text(const fs::path& path) {
    return read_text_file(path).value_or(std::string());
}

}  // namespace

std::string marker_text(const SweepPoint& point) {
    Json j;
    j["experiment"] = point.parameters.experiment;
    j["overrides"] = Json::object();
    for (const auto& [key, value] : point.parameters.overrides) {
        j["overrides"][key] = value;
    }
    j["seed"] = point.parameters.seed;
    j["assemblies"] = point.parameters.assemblies;
    j["settings"] = point.settings;
    return j.dump(2) + "\n";
}

FolderState folder_state(const fs::path& folder, const SweepPoint& point) {
    std::error_code ec;
    if (!fs::exists(folder, ec)) {
        return FolderState::kAbsent;
    }
    if (!fs::exists(folder / kCompleteMarker, ec)) {
        return FolderState::kPartial;
    }
    return file_text(folder / kCompleteMarker) == marker_text(point) ? FolderState::kComplete
                                                                     : FolderState::kOtherSeries;
}

void mark_complete(const fs::path& folder, const SweepPoint& point) {
    const fs::path marker = folder / kCompleteMarker;
    const fs::path temporary = folder / (std::string(kCompleteMarker) + ".tmp");
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << marker_text(point);
        out.flush();
        if (!out) {
            throw SweepError(temporary.string() + ": cannot write");
        }
    }
    std::error_code ec;
    fs::rename(temporary, marker, ec);
    if (ec) {
        throw SweepError(marker.string() + ": cannot write (" + ec.message() + ")");
    }
}

SeriesParameters read_marker(const fs::path& marker) {
    try {
        const Json j = Json::parse(file_text(marker));
        SeriesParameters p;
        p.experiment = j.at("experiment").get<std::string>();
        for (const auto& [key, value] : j.at("overrides").items()) {
            p.overrides.emplace_back(key, value.get<std::string>());
        }
        p.seed = j.at("seed").get<std::uint64_t>();
        p.assemblies = j.at("assemblies").get<std::uint32_t>();
        return p;
    } catch (const nlohmann::json::exception& e) {
        throw SweepError(marker.string() + ": not a sweep's completion marker (" + e.what() + ")");
    }
}

}  // namespace mitpar::sweep

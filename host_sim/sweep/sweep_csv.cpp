#include "host_sim/sweep/sweep_csv.hpp"

#include <algorithm>
#include <ostream>

namespace mitpar::sweep {
namespace {

constexpr const char* kParameterFields[] = {"experiment", "seed"};
constexpr const char* kTimingFields[] = {"wall_seconds", "speedup"};

template <std::size_t N>
bool is_one_of(const std::string& name, const char* const (&names)[N]) {
    return std::find(std::begin(names), std::end(names), name) != std::end(names);
}

std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) {
        return text;
    }
    std::string quoted = "\"";
    for (char c : text) {
        quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    }
    return quoted + "\"";
}

std::string field_of(const MergedSeries& s, const std::string& name) {
    for (const auto& [key, value] : s.fields) {
        if (key == name) {
            return value;
        }
    }
    return "";
}

// The summary fields the sweep's files take, in summary.json's order (the first series').
template <typename Keep>
std::vector<std::string> summary_columns(const SweepContents& contents, const Keep& keep) {
    std::vector<std::string> columns;
    if (!contents.series.empty()) {
        for (const auto& field : contents.series.front().fields) {
            if (keep(field.first)) {
                columns.push_back(field.first);
            }
        }
    }
    return columns;
}

void write_rows(const SweepContents& contents, const std::vector<std::string>& columns,
                bool with_parameters, std::ostream& out) {
    out << "series";
    if (with_parameters) {
        out << ",experiment,override,seed,planned_assemblies";
    }
    for (const std::string& c : columns) {
        out << ',' << c;
    }
    out << '\n';
    for (const MergedSeries& s : contents.series) {
        out << csv_field(s.folder);
        if (with_parameters) {
            out << ',' << csv_field(s.parameters.experiment) << ','
                << csv_field(overrides_text(s.parameters.overrides)) << ',' << s.parameters.seed
                << ',' << s.parameters.assemblies;
        }
        for (const std::string& c : columns) {
            out << ',' << csv_field(field_of(s, c));
        }
        out << '\n';
    }
}

}  // namespace

void write_sweep_csv(const SweepContents& contents, std::ostream& out) {
    write_rows(contents,
               summary_columns(contents,
                               [](const std::string& name) {
                                   return !is_one_of(name, kParameterFields) &&
                                          !is_one_of(name, kTimingFields);
                               }),
               true, out);
}

void write_sweep_timing_csv(const SweepContents& contents, std::ostream& out) {
    write_rows(
        contents,
        summary_columns(contents,
                        [](const std::string& name) { return is_one_of(name, kTimingFields); }),
        false, out);
}

}  // namespace mitpar::sweep

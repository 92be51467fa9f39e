#include "host_sim/sweep/sweep_table.hpp"

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <set>

#include "host_sim/series/experiments.hpp"
#include "host_sim/sweep/seed_list.hpp"

namespace mitpar::sweep {
namespace {

struct Column {
    const char* title;
    const char* field;
    int decimals;
};

constexpr Column kColumns[] = {
    {"success after 50", "success_rate_after_50", 2},
    {"PI1 after 50", "pi1_after_50", 2},
    {"distinct states", "distinct_states", 0},
    {"median branch points, last 50", "median_branch_points_last_50", 1},
};

std::string formatted(int decimals, double v) {
    char text[48];
    std::snprintf(text, sizeof(text), "%.*f", decimals, v);
    return text;
}

std::string cell(const std::vector<const MergedSeries*>& group, const Column& column) {
    std::vector<double> values;
    for (const MergedSeries* s : group) {
        if (const auto v = s->number(column.field)) {
            values.push_back(*v);
        }
    }
    if (values.empty()) {
        return "n/a";
    }
    double sum = 0.0;
    for (double v : values) {
        sum += v;
    }
    std::string text = formatted(column.decimals, sum / static_cast<double>(values.size()));
    if (group.size() == 1) {
        return text;
    }
    const auto [low, high] = std::minmax_element(values.begin(), values.end());
    text += " (" + formatted(column.decimals, *low) + "-" + formatted(column.decimals, *high);
    if (values.size() < group.size()) {
        text += "; " + std::to_string(values.size()) + " of " + std::to_string(group.size());
    }
    return text + ")";
}

std::string thesis_result(const std::string& experiment) {
    try {
        return series::find_experiment(experiment).thesis_result;
    } catch (const series::UnknownExperiment&) {
        return "";
    }
}

// "9 experiments, seeds 1-10, 150 assemblies each".
std::string what_was_swept(const SweepContents& contents,
                           const std::vector<std::vector<const MergedSeries*>>& groups) {
    std::set<std::string> experiments;
    std::set<std::uint64_t> seeds;
    std::set<std::uint32_t> assemblies;
    bool overrides = false;
    for (const MergedSeries& s : contents.series) {
        experiments.insert(s.parameters.experiment);
        seeds.insert(s.parameters.seed);
        assemblies.insert(s.parameters.assemblies);
        overrides = overrides || !s.parameters.overrides.empty();
    }
    std::string sizes;
    for (std::uint32_t a : assemblies) {
        sizes += (sizes.empty() ? "" : ", ") + std::to_string(a);
    }
    const std::size_t n = experiments.size();
    return std::to_string(contents.series.size()) + " series: " + std::to_string(n) +
           (n == 1 ? " experiment" : " experiments") +
           (overrides ? " in " + std::to_string(groups.size()) + " settings" : "") + ", seeds " +
           seed_list_text({seeds.begin(), seeds.end()}) + ", " + sizes + " assemblies each";
}

}  // namespace

void write_sweep_table(const SweepContents& contents, std::ostream& out) {
    std::vector<std::vector<const MergedSeries*>> groups;
    bool overrides = false;
    for (const MergedSeries& s : contents.series) {
        if (groups.empty() || groups.back().front()->group != s.group) {
            groups.emplace_back();
        }
        groups.back().push_back(&s);
        overrides = overrides || !s.parameters.overrides.empty();
    }
    out << what_was_swept(contents, groups)
        << " (mean over the seeds, the range in brackets; `ran to the end`: series that "
           "finished every planned assembly).\n\n";
    out << "| experiment |" << (overrides ? " override |" : "") << " ran to the end |";
    for (const Column& c : kColumns) {
        out << ' ' << c.title << " |";
    }
    out << " thesis |\n|---|" << (overrides ? "---|" : "") << "---|";
    for (std::size_t i = 0; i < std::size(kColumns); ++i) {
        out << "---|";
    }
    out << "---|\n";
    for (const auto& group : groups) {
        const SeriesParameters& p = group.front()->parameters;
        std::size_t completed = 0;
        for (const MergedSeries* s : group) {
            completed += s->number("completed").value_or(0.0) != 0.0 ? 1 : 0;
        }
        out << "| `" << p.experiment << "` |";
        if (overrides) {
            out << ' ' << (p.overrides.empty() ? "" : "`" + overrides_text(p.overrides) + "`")
                << " |";
        }
        out << ' ' << completed << '/' << group.size() << " |";
        for (const Column& c : kColumns) {
            out << ' ' << cell(group, c) << " |";
        }
        out << ' ' << thesis_result(p.experiment) << " |\n";
    }
}

}  // namespace mitpar::sweep

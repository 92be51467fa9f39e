#include "host_sim/sweep/sweep_grid.hpp"

#include <cctype>
#include <set>
#include <sstream>

#include "host_sim/series/make_plan.hpp"
#include "host_sim/series/run_config_table.hpp"
#include "host_sim/sweep/sweep_error.hpp"
#include "host_sim/sweep/toml_values.hpp"

namespace mitpar::sweep {
namespace {

using Overrides = std::vector<std::pair<std::string, std::string>>;

std::string folder_safe(const std::string& text) {
    std::string out;
    for (unsigned char c : text) {
        const bool kept =
            std::isalnum(c) || c == '.' || c == '_' || c == '=' || c == '+' || c == '-';
        out += kept ? static_cast<char>(c) : '-';
    }
    return out;
}

// The value `choice` of a varied key taken from the sweep file's `[vary]`: moved out of a
// fresh parse so that it keeps its line.
toml::table file_value(toml::table& file_root, const VariedKey& key, std::size_t choice) {
    toml::node* node = file_root.get("vary");
    std::size_t begin = 0;
    for (std::size_t dot = key.key.find('.');; dot = key.key.find('.', begin)) {
        const std::string part =
            key.key.substr(begin, dot == std::string::npos ? dot : dot - begin);
        node = node->as_table()->get(part);
        if (dot == std::string::npos) {
            break;
        }
        begin = dot + 1;
    }
    toml::table holder;
    node->as_array()->get(choice)->visit([&](auto& v) { holder.insert("v", std::move(v)); });
    return holder;
}

// The run config of one experiment and combination, as the run config's reader gets it.
toml::table series_table(const SweepSpec& spec, const std::string& experiment,
                         const std::vector<std::size_t>& choice) {
    toml::table root;
    toml::table file_root;
    if (spec.file) {
        file_root = parse_toml(spec.file->text, spec.file->name);
        for (auto& [raw, node] : file_root) {
            const std::string name(raw.str());
            if (name != "experiments" && name != "seeds" && name != "vary") {
                node.visit([&](auto& v) { root.insert_or_assign(name, std::move(v)); });
            }
        }
    }
    root.insert_or_assign("experiment", experiment);
    for (std::size_t k = 0; k < spec.varied.size(); ++k) {
        const VariedKey& key = spec.varied[k];
        toml::table holder = key.from_file ? file_value(file_root, key, choice[k])
                                           : parse_toml_value(key.toml[choice[k]]);
        toml::node& value = *holder.get("v");
        if (key.from_file) {
            put_at_key(root, key.key, std::move(value));
        } else {
            // A copy has no source position: errors name the flag (series_source).
            value.visit([&](auto& v) {
                auto copy = v;
                put_at_key(root, key.key, std::move(copy));
            });
        }
    }
    return root;
}

// What the run config's reader names for values without a position of their own.
std::string series_source(const SweepSpec& spec, const std::vector<std::size_t>& choice) {
    std::string flags;
    for (std::size_t k = 0; k < spec.varied.size(); ++k) {
        if (!spec.varied[k].from_file) {
            flags += (flags.empty() ? "" : " ") + std::string("--vary ") + spec.varied[k].key +
                     "=" + spec.varied[k].shown[choice[k]];
        }
    }
    if (!flags.empty()) {
        return flags;
    }
    return spec.file ? spec.file->name : "mitpar-sim sweep";
}

std::string phases_text(const series::SeriesPlan& plan) {
    std::string out;
    for (const series::SeriesPhase& p : plan.phases) {
        out += (out.empty() ? "" : ", ") + p.name + " " + std::to_string(p.assemblies);
    }
    return out;
}

// Advances the odometer of choices; false when every combination has been made.
bool next_choice(const SweepSpec& spec, std::vector<std::size_t>& choice) {
    for (std::size_t k = choice.size(); k-- > 0;) {
        if (++choice[k] < spec.varied[k].shown.size()) {
            return true;
        }
        choice[k] = 0;
    }
    return false;
}

}  // namespace

std::string overrides_text(const Overrides& overrides) {
    std::string text;
    for (const auto& [key, value] : overrides) {
        text += (text.empty() ? "" : " ") + key + "=" + value;
    }
    return text;
}

std::string override_label(const std::string& experiment, const Overrides& overrides) {
    return overrides.empty() ? experiment : experiment + " " + overrides_text(overrides);
}

std::string group_name(const std::string& experiment, const Overrides& overrides) {
    std::string name = experiment;
    for (const auto& [key, value] : overrides) {
        name += "+" + key + "=" + value;
    }
    return folder_safe(name);
}

std::vector<SweepPoint> expand_grid(const SweepSpec& spec) {
    std::vector<SweepPoint> grid;
    std::set<std::string> folders;
    for (const std::string& experiment : spec.experiments) {
        std::vector<std::size_t> choice(spec.varied.size(), 0);
        do {
            Overrides overrides;
            for (std::size_t k = 0; k < spec.varied.size(); ++k) {
                overrides.emplace_back(spec.varied[k].key, spec.varied[k].shown[choice[k]]);
            }
            const toml::table table = series_table(spec, experiment, choice);
            std::ostringstream settings;
            settings << table;
            series::RunConfig run =
                series::run_config_from_table(table, series_source(spec, choice));
            run.source = override_label(experiment, overrides);
            for (const std::uint64_t seed : spec.seeds) {
                SweepPoint p;
                p.index = grid.size();
                try {
                    p.plan = series::make_plan(run, {spec.assemblies, seed, spec.baseline});
                } catch (const std::invalid_argument& e) {
                    throw SweepError(e.what());
                }
                p.parameters = {experiment, overrides, seed, p.plan.total_assemblies()};
                p.group = group_name(experiment, overrides);
                p.folder = p.group + "_seed" + std::to_string(seed);
                p.settings = settings.str() + "\nphases: " + phases_text(p.plan) + "\n";
                if (!folders.insert(p.folder).second) {
                    throw SweepError("two series of the sweep would share the folder '" + p.folder +
                                     "' (values that differ only in characters "
                                     "a folder name cannot hold)");
                }
                grid.push_back(std::move(p));
            }
        } while (next_choice(spec, choice));
    }
    return grid;
}

}  // namespace mitpar::sweep

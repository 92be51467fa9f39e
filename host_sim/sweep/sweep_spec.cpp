#include "host_sim/sweep/sweep_spec.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <set>

#include "host_sim/plant/config_loader.hpp"
#include "host_sim/plant/config_table.hpp"
#include "host_sim/series/experiments.hpp"
#include "host_sim/sweep/flag_text.hpp"
#include "host_sim/sweep/seed_list.hpp"
#include "host_sim/sweep/sweep_error.hpp"
#include "host_sim/sweep/text_file.hpp"
#include "host_sim/sweep/toml_values.hpp"

namespace mitpar::sweep {
namespace {

std::string where(const std::string& file, const toml::node& node) {
    return plant::where(file, node.source());
}

// The experiment and the seed of a series are the grid's axes, not keys to vary.
void refuse_axis_key(const std::string& key, const std::string& at) {
    if (key == "experiment") {
        throw SweepError(at + ": key 'experiment': a sweep names its experiments in " +
                         "'experiments' (or --experiments)");
    }
    if (key == "seed") {
        throw SweepError(at + ": key 'seed': a sweep names its seeds in 'seeds' (or --seeds)");
    }
}

void refuse_repeats(const VariedKey& v, const std::string& at) {
    std::set<std::string> seen;
    for (const std::string& s : v.shown) {
        if (!seen.insert(s).second) {
            throw SweepError(at + ": key '" + v.key + "': value " + s + " given twice");
        }
    }
}

std::vector<std::string> experiment_list(const std::vector<std::string>& names,
                                         const std::string& at) {
    std::set<std::string> seen;
    for (const std::string& name : names) {
        if (name.empty()) {
            throw SweepError(at + ": an empty experiment name");
        }
        try {
            series::find_experiment(name);
        } catch (const series::UnknownExperiment& e) {
            throw SweepError(at + ": " + e.what());
        }
        if (!seen.insert(name).second) {
            throw SweepError(at + ": experiment '" + name + "' given twice");
        }
    }
    return names;
}

std::vector<std::uint64_t> file_seeds(const toml::node& node, const std::string& at) {
    if (const auto text = node.value_exact<std::string>()) {
        return parse_seed_list(*text, where(at, node) + ": key 'seeds'");
    }
    std::vector<std::string> parts;
    if (const toml::array* list = node.as_array()) {
        for (const toml::node& n : *list) {
            const auto v = n.value_exact<std::int64_t>();
            if (!v) {
                throw SweepError(where(at, n) + ": key 'seeds': expected integers");
            }
            parts.push_back(std::to_string(*v));
        }
    } else if (const auto v = node.value_exact<std::int64_t>()) {
        parts.push_back(std::to_string(*v));
    } else {
        throw SweepError(where(at, node) +
                         ": key 'seeds': expected a list such as \"1-10\", [1, 2, 3] or 7");
    }
    std::string joined;
    for (const std::string& p : parts) {
        joined += (joined.empty() ? "" : ",") + p;
    }
    return parse_seed_list(joined, where(at, node) + ": key 'seeds'");
}

void flatten_vary(const toml::table& table, const std::string& prefix, const std::string& file,
                  std::vector<VariedKey>& out) {
    for (const auto& [raw, node] : table) {
        const std::string key = prefix + std::string(raw.str());
        // The varied key is found again by its dotted name (sweep_grid.cpp), so each part
        // must be one name.
        if (raw.str().find('.') != std::string_view::npos) {
            throw SweepError(where(file, node) + ": key 'vary." + key + "': the quoted part '" +
                             std::string(raw.str()) +
                             "' holds a '.'; write each part of the key unquoted, such as "
                             "learner.ranges.z.levels");
        }
        if (const toml::table* sub = node.as_table()) {
            flatten_vary(*sub, key + ".", file, out);
            continue;
        }
        refuse_axis_key(key, where(file, node));
        const toml::array* values = node.as_array();
        if (values == nullptr || values->empty()) {
            throw SweepError(where(file, node) + ": key 'vary." + key +
                             "': expected a list of values, such as [2.0, 2.5]");
        }
        VariedKey v;
        v.key = key;
        v.from_file = true;
        for (const toml::node& value : *values) {
            v.shown.push_back(shown_value(value));
        }
        refuse_repeats(v, where(file, node));
        out.push_back(v);
    }
}

void read_file(const SweepFile& file, SweepSpec& spec) {
    const toml::table root = parse_toml(file.text, file.name);
    for (const auto& [raw, node] : root) {
        const std::string name(raw.str());
        refuse_axis_key(name, where(file.name, node));
        if (name == "experiments") {
            const toml::array* list = node.as_array();
            std::vector<std::string> names;
            for (std::size_t i = 0; list != nullptr && i < list->size(); ++i) {
                const auto n = list->get(i)->value_exact<std::string>();
                if (!n) {
                    list = nullptr;
                    break;
                }
                names.push_back(*n);
            }
            if (list == nullptr) {
                throw SweepError(where(file.name, node) +
                                 ": key 'experiments': expected a list of names, such as "
                                 "[\"basic\", \"bold-move\"]");
            }
            spec.experiments =
                experiment_list(names, where(file.name, node) + ": key 'experiments'");
        } else if (name == "seeds") {
            spec.seeds = file_seeds(node, file.name);
        } else if (name == "vary") {
            const toml::table* vary = node.as_table();
            if (vary == nullptr) {
                throw SweepError(where(file.name, node) + ": key 'vary': expected a table [vary]");
            }
            flatten_vary(*vary, "", file.name, spec.varied);
        }
    }
}

bool is_key(const std::string& key) {
    if (key.empty() || key.front() == '.' || key.back() == '.' ||
        key.find("..") != std::string::npos) {
        return false;
    }
    return std::all_of(key.begin(), key.end(), [](unsigned char c) {
        return std::isalnum(c) || c == '_' || c == '-' || c == '.';
    });
}

VariedKey vary_flag(const std::string& flag) {
    const std::string at = "--vary '" + flag + "'";
    const std::size_t eq = flag.find('=');
    if (eq == std::string::npos) {
        throw SweepError(at + ": expected KEY=VALUE[,VALUE...]");
    }
    VariedKey v;
    v.key = trimmed(flag.substr(0, eq));
    v.flag = "--vary " + flag;
    if (!is_key(v.key)) {
        throw SweepError(at + ": '" + v.key +
                         "' is not a run-config key (dotted names, such as learner.force_limit)");
    }
    refuse_axis_key(v.key, at);
    for (const std::string& value : split_list(flag.substr(eq + 1))) {
        if (value.empty()) {
            throw SweepError(at + ": an empty value");
        }
        v.toml.push_back(toml_value_text(value));
        v.shown.push_back(shown_value(*parse_toml_value(v.toml.back()).get("v")));
    }
    refuse_repeats(v, at);
    return v;
}

}  // namespace

SweepSpec make_sweep_spec(const std::optional<SweepFile>& file, const SweepFlags& flags) {
    SweepSpec spec;
    spec.file = file;
    spec.assemblies = flags.assemblies;
    spec.baseline = flags.baseline;
    if (file) {
        read_file(*file, spec);
    }
    if (!flags.experiments.empty()) {
        spec.experiments = experiment_list(split_list(flags.experiments),
                                           "--experiments '" + flags.experiments + "'");
    } else if (spec.experiments.empty()) {
        spec.experiments = series::experiment_names();
    }
    if (!flags.seeds.empty()) {
        spec.seeds = parse_seed_list(flags.seeds, "--seeds");
    }
    if (spec.seeds.empty()) {
        throw SweepError("no seeds: give --seeds LIST (such as 1-10)" +
                         std::string(file ? " or 'seeds' in " + file->name : ""));
    }
    for (const std::string& flag : flags.vary) {
        const VariedKey v = vary_flag(flag);
        const auto same = std::find_if(spec.varied.begin(), spec.varied.end(),
                                       [&](const VariedKey& k) { return k.key == v.key; });
        if (same != spec.varied.end()) {
            *same = v;
        } else {
            spec.varied.push_back(v);
        }
    }
    // The command line's numbers win over a run config's, so a varied one would vary nothing.
    for (const VariedKey& v : spec.varied) {
        if ((v.key == "assemblies" && flags.assemblies) ||
            (v.key == "baseline" && flags.baseline)) {
            throw SweepError("key '" + v.key + "' is varied and --" + v.key +
                             " gives every series one value: give one or the other");
        }
    }
    return spec;
}

SweepFile read_sweep_file(const std::string& path) {
    const std::optional<std::string> text = read_text_file(path);
    if (!text) {
        throw SweepError(path + ": cannot read the sweep file");
    }
    return {path, *text};
}

}  // namespace mitpar::sweep

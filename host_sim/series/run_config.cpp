#include "host_sim/series/run_config.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <sstream>

#include "firmware/learner/config_keys.hpp"
#include "host_sim/plant/config_loader.hpp"
#include "host_sim/plant/config_table.hpp"
#include "host_sim/plant/presets.hpp"
#include "host_sim/series/run_config_table.hpp"

namespace mitpar::series {
namespace {

namespace fl = mitpar::firmware::learner;
using plant::ConfigError;

std::string where(const std::string& source, const toml::node& node) {
    return plant::where(source, node.source());
}

struct Integer {
    const char* name;
    std::int64_t lo;
    std::int64_t hi;
};
constexpr Integer kAssemblies{"assemblies", 1, kMaxAssemblies};
constexpr Integer kSeed{"seed", 0, std::int64_t{1} << 53};  // what a TOML double can hold
constexpr Integer kBaseline{"baseline", 0, kMaxAssemblies};
constexpr Integer kBeforeBold{"learning_before_bold", 1, kMaxAssemblies};

std::int64_t integer(const toml::node& node, const Integer& key, const std::string& source) {
    const std::optional<std::int64_t> v = node.value_exact<std::int64_t>();
    if (!v) {
        throw ConfigError(where(source, node) + ": key '" + key.name +
                          "': expected an integer in [" + std::to_string(key.lo) + ", " +
                          std::to_string(key.hi) + "]");
    }
    if (*v < key.lo || *v > key.hi) {
        throw ConfigError(where(source, node) + ": key '" + key.name + "': value " +
                          std::to_string(*v) + " out of range [" + std::to_string(key.lo) + ", " +
                          std::to_string(key.hi) + "]");
    }
    return *v;
}

std::string range_text(const fl::ConfigKey& key) {
    char text[96];
    fl::describe_range(key, text, sizeof(text));
    return text;
}

// One [learner] value through the console's key table (firmware/learner/config_keys).
void set_learner_key(const std::string& name, const toml::node& node, const std::string& source,
                     fl::Parameters& params) {
    const std::string key_name = "learner." + name;
    const fl::ConfigKey* key = fl::find_key(name.data(), name.size());
    if (key == nullptr) {
        throw ConfigError(where(source, node) + ": unknown key '" + key_name + "'");
    }
    if (name == "seed") {
        throw ConfigError(where(source, node) + ": key '" + key_name +
                          "': the series seed is the top-level 'seed' (or --seed)");
    }
    const auto wrong_type = [&] {
        return ConfigError(where(source, node) + ": key '" + key_name + "': expected " +
                           range_text(*key));
    };
    double value = 0.0;
    std::string shown;
    switch (key->kind) {
        case fl::KeyKind::kFlag:
            if (!node.is_boolean()) {
                throw wrong_type();
            }
            value = *node.value<bool>() ? 1.0 : 0.0;
            break;
        case fl::KeyKind::kStateSet: {
            const std::optional<std::string> text = node.value_exact<std::string>();
            if (!text ||
                fl::parse_value(*key, text->data(), text->size(), &value) != fl::ValueError::kOk) {
                throw wrong_type();
            }
            break;
        }
        case fl::KeyKind::kInteger:
            if (!node.is_integer()) {
                throw wrong_type();
            }
            value = static_cast<double>(*node.value<std::int64_t>());
            break;
        case fl::KeyKind::kReal:
            if (!node.is_number()) {
                throw wrong_type();
            }
            value = *node.value<double>();
            break;
    }
    if (!(value >= key->min && value <= key->max)) {
        std::ostringstream s;
        s << where(source, node) << ": key '" << key_name << "': value " << value
          << " out of range: expected " << range_text(*key);
        throw ConfigError(s.str());
    }
    key->set(params, value);
}

void apply_learner(const toml::table& table, const std::string& prefix, const std::string& source,
                   fl::Parameters& params) {
    for (const auto& [raw, node] : table) {
        const std::string name = prefix + std::string(raw.str());
        if (const toml::table* sub = node.as_table()) {
            apply_learner(*sub, name + ".", source, params);
        } else {
            set_learner_key(name, node, source, params);
        }
    }
}

const toml::table& section(const toml::node& node, const char* name, const std::string& source) {
    const toml::table* t = node.as_table();
    if (t == nullptr) {
        throw ConfigError(where(source, node) + ": key '" + name + "': expected a table [" + name +
                          "]");
    }
    return *t;
}

}  // namespace

RunConfig run_config_from_table(const toml::table& root, const std::string& source) {
    RunConfig run = run_config_for(find_experiment("basic"));
    if (const toml::node* e = root.get("experiment")) {
        const std::optional<std::string> name = e->value_exact<std::string>();
        if (!name) {
            throw ConfigError(where(source, *e) + ": key 'experiment': expected a string");
        }
        try {
            run = run_config_for(find_experiment(*name));
        } catch (const UnknownExperiment& x) {
            throw ConfigError(where(source, *e) + ": key 'experiment': " + x.what());
        }
    }
    run.source = "config:" + source;
    fl::Parameters params{run.experiment.learner, run.service};
    for (const auto& [raw, node] : root) {
        const std::string name(raw.str());
        if (name == "experiment") {
            continue;
        } else if (name == "assemblies") {
            run.assemblies = static_cast<std::uint32_t>(integer(node, kAssemblies, source));
        } else if (name == "seed") {
            run.seed = static_cast<std::uint64_t>(integer(node, kSeed, source));
        } else if (name == "baseline") {
            run.baseline = static_cast<std::uint32_t>(integer(node, kBaseline, source));
        } else if (name == "learning_before_bold") {
            if (run.experiment.learning_before_bold == 0) {
                throw ConfigError(where(source, node) +
                                  ": key 'learning_before_bold': only for experiment 'bold-move'");
            }
            run.experiment.learning_before_bold =
                static_cast<std::uint32_t>(integer(node, kBeforeBold, source));
        } else if (name == "learner") {
            apply_learner(section(node, "learner", source), "", source, params);
        } else if (name == "plant") {
            run.plant =
                plant::plant_config_from_table(section(node, "plant", source), source, run.plant);
        } else {
            throw ConfigError(where(source, node) + ": unknown key '" + name + "'");
        }
    }
    const learner::ConfigField bad = learner::validate(params.config);
    if (bad != learner::ConfigField::kNone) {
        throw ConfigError(source + ": [learner]: the configuration is inconsistent at '" +
                          learner::field_name(bad) + "'");
    }
    run.experiment.learner = params.config;
    run.service = params.settings;
    return run;
}

namespace {

// `parse` reads the TOML; its syntax errors become ConfigErrors at file:line:column.
template <typename Parse>
RunConfig parsed(const std::string& source, const Parse& parse) {
    toml::table root;
    try {
        root = parse();
    } catch (const toml::parse_error& e) {
        std::ostringstream s;
        s << source << ":" << e.source().begin.line << ":" << e.source().begin.column << ": "
          << e.description();
        throw ConfigError(s.str());
    }
    return run_config_from_table(root, source);
}

}  // namespace

RunConfig run_config_for(const Experiment& experiment) {
    RunConfig run;
    run.experiment = experiment;
    run.plant = plant::preset(experiment.plant_preset);
    run.source = experiment.name;
    return run;
}

RunConfig load_run_config_string(const std::string& text, const std::string& source_name) {
    return parsed(source_name, [&] { return toml::parse(text, source_name); });
}

RunConfig load_run_config_file(const std::string& path) {
    return parsed(path, [&] { return toml::parse_file(path); });
}

std::vector<std::string> run_config_keys() {
    std::vector<std::string> out;
    std::string names;
    for (const std::string& n : experiment_names()) {
        names += " " + n;
    }
    out.push_back("experiment  one of:" + names);
    for (const Integer& k : {kAssemblies, kSeed, kBaseline, kBeforeBold}) {
        out.push_back(std::string(k.name) + "  an integer in [" + std::to_string(k.lo) + ", " +
                      std::to_string(k.hi) + "]");
    }
    for (const fl::ConfigKey& k : fl::config_keys()) {
        if (std::string(k.name) != "seed") {
            out.push_back(std::string("learner.") + k.name + "  " + range_text(k));
        }
    }
    for (const std::string& k : plant::config_keys()) {
        out.push_back("plant." + k);
    }
    return out;
}

}  // namespace mitpar::series

#include "host_sim/plant/config_loader.hpp"

#include <toml++/toml.h>
#include <cctype>
#include <functional>
#include <sstream>

#include "host_sim/plant/config_table.hpp"
#include "host_sim/plant/presets.hpp"
#include "host_sim/plant/units.hpp"

namespace mitpar::plant {
namespace {

struct Key {
    std::string name;
    double lo;
    double hi;
    std::function<double&(PlantConfig&)> number;  // empty for booleans
    std::function<bool&(PlantConfig&)> flag;
    const char* unit;
};

std::string lower(std::string s) {
    for (char& ch : s) {
        ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    }
    return s;
}

std::vector<Key> schema() {
    std::vector<Key> k;
    auto num = [&k](std::string name, double lo, double hi, const char* unit,
                    std::function<double&(PlantConfig&)> f) {
        k.push_back({std::move(name), lo, hi, std::move(f), nullptr, unit});
    };
    num("peg.width", 0.01, 20.0, "in", [](PlantConfig& c) -> double& { return c.model.peg.width; });
    num("peg.length", 0.01, 50.0, "in",
        [](PlantConfig& c) -> double& { return c.model.peg.length; });
    num("hole.width", 0.01, 20.0, "in",
        [](PlantConfig& c) -> double& { return c.model.hole.width; });
    num("hole.depth", 0.01, 50.0, "in",
        [](PlantConfig& c) -> double& { return c.model.hole.depth; });
    num("hole.chamfer_width", 0.0, 5.0, "in",
        [](PlantConfig& c) -> double& { return c.model.hole.chamfer_width; });
    num("hole.chamfer_depth", 0.0, 5.0, "in",
        [](PlantConfig& c) -> double& { return c.model.hole.chamfer_depth; });
    num("friction.mu_static", 0.0, 2.0, "",
        [](PlantConfig& c) -> double& { return c.model.friction.mu_static; });
    num("friction.mu_kinetic", 0.0, 2.0, "",
        [](PlantConfig& c) -> double& { return c.model.friction.mu_kinetic; });
    num("friction.stochastic_sigma", 0.0, 1.0, "",
        [](PlantConfig& c) -> double& { return c.model.friction.stochastic_sigma; });
    k.push_back({"friction.stochastic", 0, 1, nullptr,
                 [](PlantConfig& c) -> bool& { return c.model.friction.stochastic; }, ""});
    num("compliance.kx", 0.01, 1e6, "lb/in",
        [](PlantConfig& c) -> double& { return c.model.compliance.kx; });
    num("compliance.kz", 0.01, 1e6, "lb/in",
        [](PlantConfig& c) -> double& { return c.model.compliance.kz; });
    num("compliance.ktheta", 0.001, 1e5, "in·lb/deg",
        [](PlantConfig& c) -> double& { return c.model.compliance.ktheta; });
    num("compliance.centre", -50.0, 50.0, "in above the tip",
        [](PlantConfig& c) -> double& { return c.model.compliance.centre; });
    num("contact.normal_stiffness", 10.0, 1e8, "lb/in",
        [](PlantConfig& c) -> double& { return c.model.stiffness.normal; });
    num("contact.tangential_stiffness", 10.0, 1e8, "lb/in",
        [](PlantConfig& c) -> double& { return c.model.stiffness.tangential; });
    num("sensor.offset", -50.0, 50.0, "in above the tip",
        [](PlantConfig& c) -> double& { return c.sensor_offset; });
    num("sensor.cutoff_hz", 1.0, 10000.0, "Hz",
        [](PlantConfig& c) -> double& { return c.sensor.cutoff_hz; });
    num("sensor.offset_max", 0.0, 25.0, "lb",
        [](PlantConfig& c) -> double& { return c.sensor.offset_max; });
    num("sensor.drift_max_per_s", 0.0, 0.1, "lb/s",
        [](PlantConfig& c) -> double& { return c.sensor.drift_max_per_s; });
    static const char* kChannels[kJr3Channels] = {"fx", "fy", "fz", "mx", "my", "mz"};
    for (int i = 0; i < kJr3Channels; ++i) {
        num(std::string("sensor.noise_") + kChannels[i], 0.0, 1.0, "lb or in·lb, 1 sigma",
            [i](PlantConfig& c) -> double& { return c.sensor.noise_sigma[i]; });
        num(std::string("sensor.full_scale_") + kChannels[i], 0.1, 10000.0, "lb or in·lb",
            [i](PlantConfig& c) -> double& { return c.sensor.full_scale[i]; });
    }
    num("initial_errors.theta_limit", 0.0, 30.0, "deg (2 sigma)",
        [](PlantConfig& c) -> double& { return c.initial_errors.theta_limit; });
    num("initial_errors.x_fraction", 0.0, 1.0, "of half the clearance",
        [](PlantConfig& c) -> double& { return c.initial_errors.x_fraction; });
    num("start_height", 0.0, 20.0, "in", [](PlantConfig& c) -> double& { return c.start_height; });
    num("tilt_axis_depth", 0.0, 50.0, "in under the mouth",
        [](PlantConfig& c) -> double& { return c.tilt_axis_depth; });
    for (unsigned a = 0; a < hal::kAxisCount; ++a) {
        const std::string p = "axes." + lower(mitpar_axes()[a].name) + ".";
        num(p + "inertia", 1e-6, 10.0, "lb·in·s² at the motor",
            [a](PlantConfig& c) -> double& { return c.axes[a].inertia; });
        num(p + "viscous", 0.0, 10.0, "in·lb·s/rad",
            [a](PlantConfig& c) -> double& { return c.axes[a].viscous; });
        num(p + "coulomb", 0.0, 100.0, "in·lb at the motor",
            [a](PlantConfig& c) -> double& { return c.axes[a].coulomb; });
        num(p + "stiction", 0.0, 100.0, "in·lb at the motor",
            [a](PlantConfig& c) -> double& { return c.axes[a].stiction; });
        num(p + "torque_constant", 0.01, 100.0, "in·lb/A",
            [a](PlantConfig& c) -> double& { return c.axes[a].torque_constant; });
        num(p + "amplifier_gain", 0.01, 100.0, "A/V",
            [a](PlantConfig& c) -> double& { return c.axes[a].amplifier_gain; });
        num(p + "current_limit", 0.01, 100.0, "A",
            [a](PlantConfig& c) -> double& { return c.axes[a].current_limit; });
        num(p + "counts_per_motor_rev", 1.0, 1e7, "counts",
            [a](PlantConfig& c) -> double& { return c.axes[a].counts_per_motor_rev; });
    }
    return k;
}

std::string fmt_range(const Key& k) {
    std::ostringstream s;
    s << "[" << k.lo << ", " << k.hi << "]" << (k.unit[0] != 0 ? " " : "") << k.unit;
    return s.str();
}

// Angles in files are in degrees (what people write); the plant works in radians.
double from_file_units(const std::string& name, double v) {
    if (name == "compliance.ktheta") {
        return v * 180.0 / kPi;
    }
    return name == "initial_errors.theta_limit" ? deg_to_rad(v) : v;
}

void apply(const toml::table& table, const std::string& prefix, const std::vector<Key>& keys,
           const std::string& source, PlantConfig& config) {
    for (const auto& [raw_key, node] : table) {
        const std::string name = prefix + std::string(raw_key.str());
        if (prefix.empty() && name == "preset") {
            continue;  // applied first, by the caller
        }
        if (const toml::table* sub = node.as_table()) {
            apply(*sub, name + ".", keys, source, config);
            continue;
        }
        const Key* key = nullptr;
        for (const Key& k : keys) {
            key = k.name == name ? &k : key;
        }
        if (key == nullptr) {
            throw ConfigError(where(source, node.source()) + ": unknown key '" + name + "'");
        }
        if (key->flag) {
            const auto b = node.value<bool>();
            if (!node.is_boolean() || !b) {
                throw ConfigError(where(source, node.source()) + ": key '" + name +
                                  "': expected true or false");
            }
            key->flag(config) = *b;
            continue;
        }
        if (!node.is_number()) {
            throw ConfigError(where(source, node.source()) + ": key '" + name +
                              "': expected a number in " + fmt_range(*key));
        }
        const double v = *node.value<double>();
        if (!(v >= key->lo && v <= key->hi)) {
            std::ostringstream s;
            s << where(source, node.source()) << ": key '" << name << "': value " << v
              << " out of range " << fmt_range(*key);
            throw ConfigError(s.str());
        }
        key->number(config) = from_file_units(name, v);
    }
}

void cross_check(const PlantConfig& c, const std::string& source) {
    if (!(c.model.hole.width > c.model.peg.width)) {
        throw ConfigError(source + ": hole.width must exceed peg.width");
    }
    if (c.model.friction.mu_kinetic > c.model.friction.mu_static) {
        throw ConfigError(source + ": friction.mu_kinetic must not exceed friction.mu_static");
    }
    for (const AxisParams& a : c.axes) {
        if (a.stiction < a.coulomb) {
            throw ConfigError(source + ": axes." + lower(a.name) +
                              ".stiction must not be below its coulomb");
        }
    }
}

PlantConfig from_table(const toml::table& root, const std::string& source,
                       const PlantConfig& base) {
    PlantConfig config = base;
    if (const toml::node* p = root.get("preset")) {
        const auto name = p->value<std::string>();
        if (!name) {
            throw ConfigError(where(source, p->source()) + ": key 'preset': expected a string");
        }
        try {
            config = preset(*name);
        } catch (const std::invalid_argument& e) {
            throw ConfigError(where(source, p->source()) + ": key 'preset': " + e.what());
        }
    }
    apply(root, "", schema(), source, config);
    cross_check(config, source);
    return config;
}

}  // namespace

std::string where(const std::string& source, const toml::source_region& region) {
    std::ostringstream s;
    s << (region.path ? *region.path : source);
    if (region.begin.line > 0) {
        s << ":" << region.begin.line << ":" << region.begin.column;
    }
    return s.str();
}

PlantConfig plant_config_from_table(const toml::table& table, const std::string& source,
                                    const PlantConfig& base) {
    return from_table(table, source, base);
}

PlantConfig load_config_string(const std::string& text, const std::string& source_name) {
    toml::table root;
    try {
        root = toml::parse(text, source_name);
    } catch (const toml::parse_error& e) {
        throw ConfigError(where(source_name, e.source()) + ": " + std::string(e.description()));
    }
    return from_table(root, source_name, preset("coke_can"));
}

PlantConfig load_config_file(const std::string& path) {
    toml::table root;
    try {
        root = toml::parse_file(path);
    } catch (const toml::parse_error& e) {
        throw ConfigError(where(path, e.source()) + ": " + std::string(e.description()));
    }
    return from_table(root, path, preset("coke_can"));
}

std::vector<std::string> config_keys() {
    std::vector<std::string> out;
    out.push_back("preset  one of: coke_can, steel_peg, steel_peg_compliant, test7_wrist");
    for (const Key& k : schema()) {
        out.push_back(k.name + "  " + (k.flag ? std::string("true|false") : fmt_range(k)));
    }
    return out;
}

}  // namespace mitpar::plant

#include "firmware/learner/config_keys.hpp"

#include <cmath>
#include <cstring>

#include "firmware/common/decimal_text.hpp"
#include "firmware/common/integer_printf.hpp"

namespace mitpar::firmware::learner {

namespace lrn = mitpar::learner;

namespace {

constexpr double kRangeLimit = 10000.0;  // lb, in·lb, lb/in or in: far past any sensor span
constexpr double kTravel = 10.0;         // in, either way: the cell's workspace

struct StateSetName {
    const char* name;
    lrn::StateSet set;
};
constexpr StateSetName kStateSets[] = {
    {"default5", lrn::StateSet::kDefault5},
    {"full7", lrn::StateSet::kFull7},
    {"test5", lrn::StateSet::kTest5},
    {"test6", lrn::StateSet::kTest6},
};

template <std::size_t Q>
double range_min(const Parameters& p) {
    return p.config.ranges[Q].min;
}
template <std::size_t Q>
double range_max(const Parameters& p) {
    return p.config.ranges[Q].max;
}
template <std::size_t Q>
double range_levels(const Parameters& p) {
    return p.config.ranges[Q].levels;
}
template <std::size_t Q>
void set_range_min(Parameters& p, double v) {
    p.config.ranges[Q].min = v;
}
template <std::size_t Q>
void set_range_max(Parameters& p, double v) {
    p.config.ranges[Q].max = v;
}
template <std::size_t Q>
void set_range_levels(Parameters& p, double v) {
    p.config.ranges[Q].levels = static_cast<std::int32_t>(v);
}

#define MITPAR_REAL(key, lo, hi, live, field)                                           \
    {                                                                                   \
        key, KeyKind::kReal, lo, hi, live, [](const Parameters& p) { return p.field; }, \
            [](Parameters& p, double v) { p.field = v; }                                \
    }
#define MITPAR_FLAG(key, live, field)                                                             \
    {                                                                                             \
        key, KeyKind::kFlag, 0, 1, live, [](const Parameters& p) { return p.field ? 1.0 : 0.0; }, \
            [](Parameters& p, double v) { p.field = v != 0.0; }                                   \
    }
#define MITPAR_RANGE(q, name)                                                                    \
    {"ranges." name ".min", KeyKind::kReal,  -kRangeLimit, kRangeLimit, false,                   \
     range_min<q>,          set_range_min<q>},                                                   \
        {"ranges." name ".max", KeyKind::kReal,  -kRangeLimit, kRangeLimit, false,               \
         range_max<q>,          set_range_max<q>},                                               \
    {                                                                                            \
        "ranges." name ".levels", KeyKind::kInteger, 2, lrn::kMaxLevels, false, range_levels<q>, \
            set_range_levels<q>                                                                  \
    }

constexpr ConfigKey kKeys[] = {
    MITPAR_REAL("increment_z", 0.0001, 1.0, false, config.increment_z),
    MITPAR_REAL("increment_x", 0.0001, 0.5, false, config.increment_x),
    MITPAR_REAL("increment_theta", 0.00001, 0.1, false, config.increment_theta),
    MITPAR_REAL("x_theta_coupling", -100.0, 100.0, false, config.x_theta_coupling),
    MITPAR_REAL("force_limit", 0.01, 100.0, false, config.force_limit),
    MITPAR_REAL("torque_arm", 0.01, 100.0, false, config.torque_arm),
    MITPAR_FLAG("hysteresis", false, config.hysteresis),
    MITPAR_FLAG("keep_rejected_steps", false, config.keep_rejected_steps),
    MITPAR_REAL("lower_force_limit", 0.001, 100.0, false, config.lower_force_limit),
    MITPAR_REAL("z_finish_position", -kTravel, kTravel, false, config.z_finish_position),
    MITPAR_REAL("largest_z_error", 0.0, 1.0, false, config.largest_z_error),
    MITPAR_REAL("finish_force", 0.01, 500.0, false, config.finish_force),
    {"state_set", KeyKind::kStateSet, 0, 3, false,
     [](const Parameters& p) { return static_cast<double>(p.config.state_set); },
     [](Parameters& p, double v) { p.config.state_set = static_cast<lrn::StateSet>(v); }},
    MITPAR_RANGE(0, "fx"),
    MITPAR_RANGE(1, "fz"),
    MITPAR_RANGE(2, "ftheta"),
    MITPAR_RANGE(3, "dfx_dz"),
    MITPAR_RANGE(4, "dfz_dz"),
    MITPAR_RANGE(5, "dftheta_dz"),
    MITPAR_RANGE(6, "z"),
    MITPAR_FLAG("flexible_range", false, config.flexible_range),
    MITPAR_FLAG("use_experience", true, config.use_experience),
    MITPAR_FLAG("bold_move", true, config.bold_move),
    MITPAR_REAL("bold_theta_per_x", -100.0, 100.0, true, config.bold_theta_per_x),
    {"max_moves_per_branch_point", KeyKind::kInteger, 1, 100000, false,
     [](const Parameters& p) { return static_cast<double>(p.config.max_moves_per_branch_point); },
     [](Parameters& p, double v) {
         p.config.max_moves_per_branch_point = static_cast<std::uint32_t>(v);
     }},
    MITPAR_REAL("start_x", -kTravel, kTravel, false, settings.start_x),
    MITPAR_REAL("start_z", -kTravel, kTravel, false, settings.start_z),
    MITPAR_REAL("start_theta", -1.0, 1.0, false, settings.start_theta),
    MITPAR_REAL("retract_z", -kTravel, kTravel, false, settings.retract_z),
    MITPAR_REAL("probe_travel", 0.001, 2.0 * kTravel, false, settings.probe_travel),
    {"seed", KeyKind::kInteger, 0, 4294967295.0, false,
     [](const Parameters& p) { return static_cast<double>(p.settings.seed); },
     [](Parameters& p, double v) { p.settings.seed = static_cast<std::uint64_t>(v); }},
    {"answer_timeout_s", KeyKind::kInteger, 1, 3600, true,
     [](const Parameters& p) { return static_cast<double>(p.settings.answer_timeout / 1000000); },
     [](Parameters& p, double v) {
         p.settings.answer_timeout = static_cast<hal::Microseconds>(v) * 1000000;
     }},
    {"heartbeat_ms", KeyKind::kInteger, 1, 10000, true,
     [](const Parameters& p) { return static_cast<double>(p.settings.heartbeat_period / 1000); },
     [](Parameters& p, double v) {
         p.settings.heartbeat_period = static_cast<hal::Microseconds>(v) * 1000;
     }},
};

#undef MITPAR_REAL
#undef MITPAR_FLAG
#undef MITPAR_RANGE

bool equals(const char* a, std::size_t length, const char* b) {
    return std::strlen(b) == length && std::strncmp(a, b, length) == 0;
}

bool parse_flag(const char* text, std::size_t length, double* out) {
    static constexpr const char* kOn[] = {"1", "on", "true", "yes"};
    static constexpr const char* kOff[] = {"0", "off", "false", "no"};
    for (std::size_t i = 0; i < 4; ++i) {
        if (equals(text, length, kOn[i])) {
            *out = 1.0;
            return true;
        }
        if (equals(text, length, kOff[i])) {
            *out = 0.0;
            return true;
        }
    }
    return false;
}

bool parse_number(const char* text, std::size_t length, double* out) {
    return parse_decimal(text, length, out);
}

}  // namespace

std::span<const ConfigKey> config_keys() {
    return kKeys;
}

const ConfigKey* find_key(const char* name, std::size_t length) {
    for (const ConfigKey& key : kKeys) {
        if (equals(name, length, key.name)) {
            return &key;
        }
    }
    return nullptr;
}

ValueError parse_value(const ConfigKey& key, const char* text, std::size_t length, double* out) {
    double value = 0.0;
    switch (key.kind) {
        case KeyKind::kFlag:
            if (!parse_flag(text, length, &value)) {
                return ValueError::kMalformed;
            }
            break;
        case KeyKind::kStateSet: {
            bool found = false;
            for (const StateSetName& s : kStateSets) {
                if (equals(text, length, s.name)) {
                    value = static_cast<double>(s.set);
                    found = true;
                }
            }
            if (!found) {
                return ValueError::kMalformed;
            }
            break;
        }
        case KeyKind::kReal:
        case KeyKind::kInteger:
            if (!parse_number(text, length, &value)) {
                return ValueError::kMalformed;
            }
            break;
    }
    if (value < key.min || value > key.max) {
        return ValueError::kOutOfRange;
    }
    // In range, so the cast is exact for every integral value.
    if (key.kind == KeyKind::kInteger &&
        static_cast<double>(static_cast<std::int64_t>(value)) != value) {
        return ValueError::kNotAnInteger;
    }
    *out = value;
    return ValueError::kOk;
}

void describe_range(const ConfigKey& key, char* out, std::size_t size) {
    switch (key.kind) {
        case KeyKind::kReal:
        case KeyKind::kInteger: {
            const bool real = key.kind == KeyKind::kReal;
            char low[kDecimalTextCapacity];
            char high[kDecimalTextCapacity];
            if (real) {
                format_general(key.min, low, sizeof low);
                format_general(key.max, high, sizeof high);
            } else {
                format_fixed(key.min, 0, low, sizeof low);
                format_fixed(key.max, 0, high, sizeof high);
            }
            format_text(out, size, "%s in [%s, %s]", real ? "a number" : "an integer", low, high);
            return;
        }
        case KeyKind::kFlag:
            format_text(out, size, "on or off (1/0, true/false, yes/no)");
            return;
        case KeyKind::kStateSet:
            format_text(out, size, "one of default5 full7 test5 test6");
            return;
    }
}

void format_value(const ConfigKey& key, double value, char* out, std::size_t size) {
    switch (key.kind) {
        case KeyKind::kReal:
            format_general(value, out, size);
            return;
        case KeyKind::kInteger:
            format_fixed(value, 0, out, size);
            return;
        case KeyKind::kFlag:
            format_text(out, size, "%s", value != 0.0 ? "on" : "off");
            return;
        case KeyKind::kStateSet: {
            const auto index = static_cast<std::size_t>(value);
            format_text(out, size, "%s", index < 4 ? kStateSets[index].name : "unknown");
            return;
        }
    }
}

}  // namespace mitpar::firmware::learner

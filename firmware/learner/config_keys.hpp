// The names `set KEY VALUE` knows: every LearnerConfig field and the service settings,
// each with its allowed range (narrower than validate() where validate() only asks for
// "positive" or "finite", so that a typo cannot command a one-foot move).
//
//   increment_z, increment_x, increment_theta, x_theta_coupling, force_limit, torque_arm,
//   hysteresis, lower_force_limit, z_finish_position, largest_z_error, finish_force,
//   state_set (default5 | full7 | test5 | test6),
//   ranges.<q>.min / .max / .levels for q in fx fz ftheta dfx_dz dfz_dz dftheta_dz z,
//   flexible_range, use_experience, bold_move, bold_theta_per_x,
//   max_moves_per_branch_point,
//   start_x, start_z, start_theta, retract_z, probe_travel, seed, answer_timeout_s,
//   heartbeat_ms
//
// Flags take 0/1, on/off, true/false or yes/no. Keys marked live may change while a
// series runs (they take effect from the next assembly); the others would change the
// meaning of the states the running series is storing.
#pragma once

#include <cstddef>
#include <span>

#include "firmware/learner/service_settings.hpp"
#include "learner/config.hpp"

namespace mitpar::firmware::learner {

struct Parameters {
    mitpar::learner::LearnerConfig config{};
    ServiceSettings settings{};
};

enum class KeyKind : unsigned char { kReal, kInteger, kFlag, kStateSet };

struct ConfigKey {
    const char* name;
    KeyKind kind;
    double min;
    double max;
    bool live;
    double (*get)(const Parameters&);
    void (*set)(Parameters&, double);
};

std::span<const ConfigKey> config_keys();
// Null if no key has exactly this name.
const ConfigKey* find_key(const char* name, std::size_t length);

enum class ValueError : unsigned char { kOk, kMalformed, kNotAnInteger, kOutOfRange };

// Parses `text` for `key` (numbers, flags and state-set names), then checks the range.
ValueError parse_value(const ConfigKey& key, const char* text, std::size_t length, double* out);

// What the key accepts, e.g. "a number in [0.0001, 1]" or "one of default5 full7 ...".
// NUL-terminated, cut short to fit.
void describe_range(const ConfigKey& key, char* out, std::size_t size);
// The value as the key's kind prints it (e.g. "on", "test5", "0.025").
void format_value(const ConfigKey& key, double value, char* out, std::size_t size);

}  // namespace mitpar::firmware::learner

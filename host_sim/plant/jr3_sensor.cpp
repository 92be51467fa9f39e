#include "host_sim/plant/jr3_sensor.hpp"

#include <cmath>
#include <stdexcept>

#include "host_sim/plant/units.hpp"

namespace mitpar::plant {
namespace {

namespace fio = firmware::force_io;

using Matrix6 = std::array<std::array<double, kJr3Channels>, kJr3Channels>;

bool invert6(const Matrix6& m, Matrix6& out) {
    double a[kJr3Channels][2 * kJr3Channels];
    for (int i = 0; i < kJr3Channels; ++i) {
        for (int j = 0; j < kJr3Channels; ++j) {
            a[i][j] = m[i][j];
            a[i][j + kJr3Channels] = i == j ? 1.0 : 0.0;
        }
    }
    for (int col = 0; col < kJr3Channels; ++col) {
        int pivot = col;
        for (int r = col + 1; r < kJr3Channels; ++r) {
            if (std::fabs(a[r][col]) > std::fabs(a[pivot][col])) {
                pivot = r;
            }
        }
        if (std::fabs(a[pivot][col]) < 1e-12) {
            return false;
        }
        for (int j = 0; j < 2 * kJr3Channels; ++j) {
            std::swap(a[col][j], a[pivot][j]);
        }
        const double inv = 1.0 / a[col][col];
        for (int j = 0; j < 2 * kJr3Channels; ++j) {
            a[col][j] *= inv;
        }
        for (int r = 0; r < kJr3Channels; ++r) {
            if (r == col) {
                continue;
            }
            const double f = a[r][col];
            for (int j = 0; j < 2 * kJr3Channels; ++j) {
                a[r][j] -= f * a[col][j];
            }
        }
    }
    for (int i = 0; i < kJr3Channels; ++i) {
        for (int j = 0; j < kJr3Channels; ++j) {
            out[i][j] = a[i][j + kJr3Channels];
        }
    }
    return true;
}

}  // namespace

fio::DecouplingMatrix Jr3Params::default_decoupling() {
    fio::DecouplingMatrix m{};
    for (int i = 0; i < kJr3Channels; ++i) {
        for (int j = 0; j < kJr3Channels; ++j) {
            // A fixed, plausible cross-talk pattern of up to 3%.
            m[i][j] = i == j ? 1.0F : static_cast<float>(0.03 * std::sin(1.7 * i + 2.3 * j + 0.5));
        }
    }
    return m;
}

fio::Jr3Calibration Jr3Params::calibration() const {
    fio::Jr3Calibration c;
    c.matrix = decoupling;
    for (int i = 0; i < kJr3Channels; ++i) {
        c.full_scale[i] = static_cast<float>(full_scale[i]);
    }
    return c;
}

Jr3Sensor::Jr3Sensor(const Jr3Params& params, std::uint64_t seed) : p_(params), rng_(seed) {
    Matrix6 m{};
    for (int i = 0; i < kJr3Channels; ++i) {
        for (int j = 0; j < kJr3Channels; ++j) {
            m[i][j] = p_.decoupling[i][j];
        }
    }
    if (!invert6(m, coupling_)) {
        throw std::invalid_argument("JR3 decoupling matrix is singular");
    }
    for (int i = 0; i < kJr3Channels; ++i) {
        offset_[i] = rng_.uniform(-p_.offset_max, p_.offset_max);
        initial_offset_[i] = offset_[i];
        drift_[i] = rng_.uniform(-p_.drift_max_per_s, p_.drift_max_per_s);
        noise_counts_[i] = p_.noise_sigma[i] / p_.full_scale[i] * fio::kFullScaleCounts;
    }
}

namespace {

// fmax(min, fmin(max, counts)) as two compares, not two library calls per channel: the same
// value for every input, a NaN (a plant gone wrong) included, which reads the top end.
double at_converter_ends(double counts) {
    if (!(counts <= kJr3CountMax)) {
        return kJr3CountMax;
    }
    return counts < kJr3CountMin ? kJr3CountMin : counts;
}

}  // namespace

void Jr3Sensor::step(double dt, const Wrench6& wrench) {
    if (dt != alpha_dt_) {
        alpha_dt_ = dt;
        alpha_ = 1.0 - std::exp(-2.0 * kPi * p_.cutoff_hz * dt);  // one-pole, exact for dt
    }
    constexpr double kCounts = fio::kFullScaleCounts;
    // Decoupled counts the image should recover, mixed back into raw channels.
    Wrench6 target{};
    for (int j = 0; j < kJr3Channels; ++j) {
        target[j] = wrench[j] / p_.full_scale[j] * kCounts;
    }
    for (int i = 0; i < kJr3Channels; ++i) {
        offset_[i] += drift_[i] * dt;
        if (std::fabs(offset_[i] - initial_offset_[i]) > p_.drift_band) {
            offset_[i] = initial_offset_[i] + std::copysign(p_.drift_band, drift_[i]);
            drift_[i] = -drift_[i];
        }
        double raw = offset_[i] / p_.full_scale[i] * kCounts;
        for (int j = 0; j < kJr3Channels; ++j) {
            raw += coupling_[i][j] * target[j];
        }
        filtered_[i] = primed_ ? filtered_[i] + alpha_ * (raw - filtered_[i]) : raw;
        const double noisy = filtered_[i] + noise_counts_[i] * rng_.gaussian();
        // 15-bit conversion: a step of 2 counts, held at the converter's ends.
        const double even = 2.0 * std::nearbyint(0.5 * noisy);
        counts_[i] = static_cast<std::int16_t>(at_converter_ends(even));
    }
    primed_ = true;
    encoder_.scan(counts_, fio::kChannelExcitation, p_.excitation_counts, words_);
}

}  // namespace mitpar::plant

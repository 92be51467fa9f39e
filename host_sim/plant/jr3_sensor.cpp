#include "host_sim/plant/jr3_sensor.hpp"

#include <cmath>
#include <stdexcept>

#include "host_sim/plant/units.hpp"

namespace mitpar::plant {

Matrix6 Jr3Params::default_decoupling() {
    Matrix6 m{};
    for (int i = 0; i < kJr3Channels; ++i) {
        for (int j = 0; j < kJr3Channels; ++j) {
            // A fixed, plausible cross-talk pattern of up to 3%.
            m[i][j] = i == j ? 1.0 : 0.03 * std::sin(1.7 * i + 2.3 * j + 0.5);
        }
    }
    return m;
}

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

Jr3Sensor::Jr3Sensor(const Jr3Params& params, std::uint64_t seed) : p_(params), rng_(seed) {
    if (!invert6(p_.decoupling, coupling_)) {
        throw std::invalid_argument("JR3 decoupling matrix is singular");
    }
    for (int i = 0; i < kJr3Channels; ++i) {
        offset_[i] = rng_.uniform(-p_.offset_max, p_.offset_max);
        drift_[i] = rng_.uniform(-p_.drift_max_per_s, p_.drift_max_per_s);
    }
}

void Jr3Sensor::step(double dt, const Wrench6& wrench) {
    if (dt != alpha_dt_) {
        alpha_dt_ = dt;
        alpha_ = 1.0 - std::exp(-2.0 * kPi * p_.cutoff_hz * dt);  // one-pole, exact for dt
    }
    Jr3Frame next;
    next.sequence = static_cast<std::uint16_t>((frame_.sequence + 1) & 0x0FFF);
    for (int i = 0; i < kJr3Channels; ++i) {
        offset_[i] += drift_[i] * dt;
        double raw = offset_[i];
        for (int j = 0; j < kJr3Channels; ++j) {
            raw += coupling_[i][j] * wrench[j];
        }
        filtered_[i] = primed_ ? filtered_[i] + alpha_ * (raw - filtered_[i]) : raw;
        const double noisy = filtered_[i] + p_.noise_sigma[i] * rng_.gaussian();
        const double counts = std::nearbyint(noisy / p_.full_scale[i] * kJr3CountsFullScale);
        std::int32_t c = static_cast<std::int32_t>(
            std::fmax(kJr3CountMin - 1.0, std::fmin(kJr3CountMax + 1.0, counts)));
        if (c < kJr3CountMin || c > kJr3CountMax) {
            c = c < kJr3CountMin ? kJr3CountMin : kJr3CountMax;
            next.saturated = static_cast<std::uint8_t>(next.saturated | (1u << i));
        }
        next.counts[i] = static_cast<std::int16_t>(c);
    }
    primed_ = true;
    frame_ = next;
}

Wrench6 Jr3Decoder::decode_untared(const Jr3Frame& frame) const {
    Wrench6 raw{};
    for (int i = 0; i < kJr3Channels; ++i) {
        raw[i] = frame.counts[i] * p_.full_scale[i] / kJr3CountsFullScale;
    }
    Wrench6 out{};
    for (int i = 0; i < kJr3Channels; ++i) {
        for (int j = 0; j < kJr3Channels; ++j) {
            out[i] += p_.decoupling[i][j] * raw[j];
        }
    }
    return out;
}

Wrench6 Jr3Decoder::decode(const Jr3Frame& frame) const {
    Wrench6 w = decode_untared(frame);
    for (int i = 0; i < kJr3Channels; ++i) {
        w[i] -= tare_[i];
    }
    return w;
}

}  // namespace mitpar::plant

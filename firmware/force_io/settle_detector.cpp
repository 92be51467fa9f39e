#include "firmware/force_io/settle_detector.hpp"

#include <cmath>

namespace mitpar::firmware::force_io {

std::uint32_t settle_run_samples(float lowest_mode_hz, float sample_rate_hz) {
    if (!(lowest_mode_hz > 0.0F) || !(sample_rate_hz > 0.0F)) {
        return 0;
    }
    return static_cast<std::uint32_t>(std::floor(sample_rate_hz / lowest_mode_hz)) + 1;
}

const char* to_string(SettleState state) {
    switch (state) {
        case SettleState::kIdle:
            return "idle";
        case SettleState::kSettling:
            return "settling";
        case SettleState::kSettled:
            return "settled";
        case SettleState::kTimedOut:
            return "timed out";
    }
    return "?";
}

void SettleDetector::begin(const SettleConfig& config) {
    config_ = config;
    state_ = SettleState::kSettling;
    run_ = 0;
    seen_ = 0;
}

SettleState SettleDetector::add(const Wrench& forces) {
    if (state_ != SettleState::kSettling) {
        return state_;
    }
    ++seen_;
    if (run_ == 0 || !within_band(forces)) {
        mean_ = forces;
        run_ = 1;
    } else {
        ++run_;
        const float weight = 1.0F / static_cast<float>(run_);
        for (std::size_t i = 0; i < kWrenchComponents; ++i) {
            mean_[i] += (forces[i] - mean_[i]) * weight;
        }
    }
    if (run_ >= config_.run_samples) {
        state_ = SettleState::kSettled;
    } else if (seen_ >= config_.timeout_samples) {
        state_ = SettleState::kTimedOut;
    }
    return state_;
}

bool SettleDetector::within_band(const Wrench& forces) const {
    for (std::size_t i = 0; i < kWrenchComponents; ++i) {
        if (config_.monitored[i] && std::fabs(forces[i] - mean_[i]) > config_.band[i]) {
            return false;
        }
    }
    return true;
}

}  // namespace mitpar::firmware::force_io

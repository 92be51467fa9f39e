#include "firmware/force_io/offset_reset.hpp"

namespace mitpar::firmware::force_io {

void OffsetAverager::begin(const OffsetResetConfig& config) {
    config_ = config;
    active_ = true;
    count_ = 0;
    sum_ = {};
}

OffsetOutcome OffsetAverager::add(const Wrench& uncorrected) {
    if (!active_) {
        return OffsetOutcome::kIdle;
    }
    for (std::size_t i = 0; i < kWrenchComponents; ++i) {
        const float value = uncorrected[i];
        sum_[i] += value;
        if (count_ == 0 || value < min_[i]) {
            min_[i] = value;
        }
        if (count_ == 0 || value > max_[i]) {
            max_[i] = value;
        }
    }
    if (++count_ < config_.samples) {
        return OffsetOutcome::kAveraging;
    }
    active_ = false;
    for (std::size_t i = 0; i < kWrenchComponents; ++i) {
        if (max_[i] - min_[i] > config_.max_spread[i]) {
            return OffsetOutcome::kFailed;
        }
    }
    for (std::size_t i = 0; i < kWrenchComponents; ++i) {
        offsets_[i] = sum_[i] / static_cast<float>(count_);
    }
    return OffsetOutcome::kDone;
}

}  // namespace mitpar::firmware::force_io

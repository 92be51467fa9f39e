// "Settled" (thesis App. D, move_driver: "the forces are within +/-0.05 lbs for more than
// one cycle of the lowest natural frequency of the system").
//
// A run starts with one sample; each further sample joins it if every monitored axis is
// within its band of the run's running mean, otherwise that sample starts a new run.
// The forces have settled when a run holds run_samples samples; the run's mean is the
// averaged settled wrench the learner gets after the move. No settled run within
// timeout_samples of begin() reports a timeout. O(1) work per sample.
#pragma once

#include <cstdint>

#include "firmware/force_io/wrench.hpp"

namespace mitpar::firmware::force_io {

struct SettleConfig {
    Wrench band{0.05F, 0.05F, 0.05F, 0.05F, 0.05F, 0.05F};  // ± lb, ± in·lb
    std::array<bool, kWrenchComponents> monitored{true, true, true, true, true, true};
    // Samples covering more than one period of the lowest mode: 12 Hz bolted down
    // (83.3 ms) at 1000 samples/s -> 84 (settle_run_samples(12, 1000)).
    std::uint32_t run_samples = 84;
    std::uint32_t timeout_samples = 2000;  // 2 s at 1000 samples/s: the thesis' fixed pause
};

// Smallest n with n sample periods longer than one period of the lowest mode.
std::uint32_t settle_run_samples(float lowest_mode_hz, float sample_rate_hz);

enum class SettleState { kIdle, kSettling, kSettled, kTimedOut };

const char* to_string(SettleState state);

class SettleDetector {
  public:
    void begin(const SettleConfig& config);
    void cancel() { state_ = SettleState::kIdle; }

    // kSettling while waiting; kSettled or kTimedOut once, then the state stays until
    // the next begin().
    SettleState add(const Wrench& forces);

    SettleState state() const { return state_; }
    const Wrench& mean() const { return mean_; }
    std::uint32_t run_length() const { return run_; }
    std::uint32_t samples_seen() const { return seen_; }
    const SettleConfig& config() const { return config_; }

  private:
    bool within_band(const Wrench& forces) const;

    SettleConfig config_{};
    SettleState state_ = SettleState::kIdle;
    std::uint32_t run_ = 0;
    std::uint32_t seen_ = 0;
    Wrench mean_{};
};

}  // namespace mitpar::firmware::force_io

// Offset reset before each assembly (thesis §3.1: "A system initialization routine resets
// the force sensor offsets before each assembly"): the mean of N samples taken with no
// contact becomes the offset. A spread above the limit on any axis means something moved
// or touched during the reset: the reset fails and the old offsets stay.
#pragma once

#include <cstdint>

#include "firmware/force_io/wrench.hpp"

namespace mitpar::firmware::force_io {

struct OffsetResetConfig {
    std::uint32_t samples = 64;
    // Largest max-min per axis accepted during the reset (lb, in·lb).
    Wrench max_spread{0.5F, 0.5F, 0.5F, 0.5F, 0.5F, 0.5F};
};

enum class OffsetOutcome { kIdle, kAveraging, kDone, kFailed };

class OffsetAverager {
  public:
    void begin(const OffsetResetConfig& config);
    void cancel() { active_ = false; }
    bool active() const { return active_; }

    // uncorrected: decoupled forces before any offset is subtracted.
    OffsetOutcome add(const Wrench& uncorrected);

    // The latest successful result.
    const Wrench& offsets() const { return offsets_; }

  private:
    OffsetResetConfig config_{};
    bool active_ = false;
    std::uint32_t count_ = 0;
    Wrench sum_{};
    Wrench min_{};
    Wrench max_{};
    Wrench offsets_{};
};

}  // namespace mitpar::firmware::force_io

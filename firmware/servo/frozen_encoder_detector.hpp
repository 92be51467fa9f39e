// A broken encoder (cable off, counter stuck) reads the same count tick after tick
// while the servo, seeing no motion, drives ever harder. This counts the ticks on
// which the count did not change although the previous tick's drive was large.
#pragma once

#include <cstdint>

#include "firmware/servo/axis_config.hpp"

namespace mitpar::firmware::servo {

class FrozenEncoderDetector {
  public:
    void configure(FrozenEncoderLimit limit) { limit_ = limit; }

    void reset(std::int32_t counts) {
        last_counts_ = counts;
        last_drive_large_ = false;
        frozen_ticks_ = 0;
    }

    // Call once per tick with the new count; true when the encoder is judged frozen.
    bool update(std::int32_t counts) {
        if (counts == last_counts_ && last_drive_large_) {
            ++frozen_ticks_;
        } else {
            frozen_ticks_ = 0;
        }
        last_counts_ = counts;
        return frozen_ticks_ >= limit_.ticks;
    }

    // The drive this tick wrote, seen by the next update.
    void note_drive(float volts) {
        last_drive_large_ = volts >= limit_.drive_volts || volts <= -limit_.drive_volts;
    }

    std::uint16_t frozen_ticks() const { return frozen_ticks_; }

  private:
    FrozenEncoderLimit limit_{1.0f, 1};
    std::int32_t last_counts_ = 0;
    bool last_drive_large_ = false;
    std::uint16_t frozen_ticks_ = 0;
};

}  // namespace mitpar::firmware::servo

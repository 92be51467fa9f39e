// A broken encoder (cable off, counter stuck) reads the same count tick after tick
// while the servo, seeing no motion, drives ever harder. This counts the ticks on
// which the count did not change although the previous tick's drive was large. The drive
// is the DAC counts the tick wrote; the threshold in counts comes from the axis's volts
// once (frozen_drive_counts).
#pragma once

#include <cstdint>

#include "firmware/servo/axis_config.hpp"
#include "firmware/servo/dac_scale.hpp"

namespace mitpar::firmware::servo {

// The smallest DAC count whose volts reach `limit.drive_volts`; kInvalidArgument when the
// converter cannot reach it within `max_counts` (the drive's saturation).
hal::Status frozen_drive_counts(const FrozenEncoderLimit& limit, const DacScale& dac,
                                std::int16_t max_counts, std::int16_t& out);

class FrozenEncoderDetector {
  public:
    // Large: |drive| at least `drive_counts`.
    void configure(std::int16_t drive_counts, std::uint16_t ticks) {
        drive_counts_ = drive_counts;
        ticks_ = ticks;
    }

    void reset(std::int32_t counts) {
        last_counts_ = counts;
        last_drive_large_ = false;
        frozen_ticks_ = 0;
    }

    // Call once per tick with the new count; true when the encoder is judged frozen.
    bool update(std::int32_t counts) {
        const bool unchanged = counts == last_counts_;
        last_counts_ = counts;
        return update_unchanged(unchanged);
    }
    // The same for a caller that already knows whether the count changed since the last
    // reading (the tick, from its velocity estimator); reset() and update() keep the count.
    bool update_unchanged(bool unchanged) {
        if (unchanged && last_drive_large_) {
            ++frozen_ticks_;
        } else {
            frozen_ticks_ = 0;
        }
        return frozen_ticks_ >= ticks_;
    }

    // The drive this tick wrote, seen by the next update.
    void note_drive(std::int16_t dac_counts) {
        last_drive_large_ = dac_counts >= drive_counts_ || dac_counts <= -drive_counts_;
    }

    std::uint16_t frozen_ticks() const { return frozen_ticks_; }

  private:
    std::int16_t drive_counts_ = 1;
    std::uint16_t ticks_ = 1;
    std::int32_t last_counts_ = 0;
    bool last_drive_large_ = false;
    std::uint16_t frozen_ticks_ = 0;
};

}  // namespace mitpar::firmware::servo

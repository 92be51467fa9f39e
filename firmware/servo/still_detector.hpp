// A stiff axis held short of its target by stiction or a contact can dither a count either
// way for as long as it is held: its velocity estimate never reads "at rest", yet its
// position stays inside a band a few counts wide. This counts the ticks it has stayed there.
#pragma once

#include <cstdint>

namespace mitpar::firmware::servo {

class StillDetector {
  public:
    // The band in the position's units, set once (a division, kept off the servo tick).
    void configure(float band) { band_ = band; }

    void restart(float position) {
        low_ = position;
        high_ = position;
        ticks_ = 0;
    }

    // The ticks the position has stayed within the band, this one included.
    std::uint32_t update(float position) {
        const float low = position < low_ ? position : low_;
        const float high = position > high_ ? position : high_;
        if (high - low > band_) {
            restart(position);
            return 0;
        }
        low_ = low;
        high_ = high;
        return ++ticks_;
    }

  private:
    float band_ = 0.0f;
    float low_ = 0.0f;
    float high_ = 0.0f;
    std::uint32_t ticks_ = 0;
};

}  // namespace mitpar::firmware::servo

// A stiff axis held short of its target by stiction or a contact can dither a count either
// way for as long as it is held: its velocity estimate never reads "at rest", yet its
// position stays inside a band a few counts wide. This counts the ticks it has stayed there.
#pragma once

#include <cstdint>

namespace mitpar::firmware::servo {

class StillDetector {
  public:
    void restart(float position) {
        low_ = position;
        high_ = position;
        ticks_ = 0;
    }

    // The ticks the position has stayed within `band` (units), this one included.
    std::uint32_t update(float position, float band) {
        const float low = position < low_ ? position : low_;
        const float high = position > high_ ? position : high_;
        if (high - low > band) {
            restart(position);
            return 0;
        }
        low_ = low;
        high_ = high;
        return ++ticks_;
    }

  private:
    float low_ = 0.0f;
    float high_ = 0.0f;
    std::uint32_t ticks_ = 0;
};

}  // namespace mitpar::firmware::servo

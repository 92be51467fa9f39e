// A stiff axis held short of its target by stiction or a contact can dither a count either
// way for as long as it is held: its velocity estimate never reads "at rest", yet its
// position stays inside a band a few counts wide. This counts the ticks it has stayed there.
// Encoder counts, kept as offsets from where the band started, so the counter's wrap is a
// difference of two 32-bit readings.
#pragma once

#include <cstdint>

namespace mitpar::firmware::servo {

class StillDetector {
  public:
    // The band's width in whole counts: a spread of more than this leaves it.
    void configure(std::int32_t band_counts) { band_ = band_counts; }

    void restart(std::int32_t counts) {
        origin_ = counts;
        low_ = 0;
        high_ = 0;
        ticks_ = 0;
    }

    // The ticks the position has stayed within the band, this one included.
    std::uint32_t update(std::int32_t counts) {
        const auto offset = static_cast<std::int32_t>(static_cast<std::uint32_t>(counts) -
                                                      static_cast<std::uint32_t>(origin_));
        const std::int32_t low = offset < low_ ? offset : low_;
        const std::int32_t high = offset > high_ ? offset : high_;
        // Both within the band of 0, so the difference cannot overflow.
        if (offset > band_ || offset < -band_ || high - low > band_) {
            restart(counts);
            return 0;
        }
        low_ = low;
        high_ = high;
        return ++ticks_;
    }

  private:
    std::int32_t band_ = 0;
    std::int32_t origin_ = 0;
    std::int32_t low_ = 0;  // offsets from origin_
    std::int32_t high_ = 0;
    std::uint32_t ticks_ = 0;
};

}  // namespace mitpar::firmware::servo

// A test JR3: turns forces into raw counts through the identity calibration and feeds
// whole scans to a ForceIoService, advancing time one frame period per value.
#pragma once

#include <array>
#include <cmath>

#include "firmware/force_io/force_io_service.hpp"

namespace mitpar::firmware::force_io::testing {

inline RawCounts counts_for(const Wrench& forces,
                            const Wrench& full_scale = Jr3Calibration{}.full_scale) {
    RawCounts raw{};
    for (std::size_t i = 0; i < kWrenchComponents; ++i) {
        raw[i] = static_cast<std::int16_t>(std::lround(forces[i] / full_scale[i] * 16384.0F));
    }
    return raw;
}

// The identity calibration quantises to 2 counts: 0.003 lb on Fx/Fy, 0.006 on the rest.
inline constexpr float kQuantum = 2.0F * 50.0F / 16384.0F;

class SimulatedJr3 {
  public:
    explicit SimulatedJr3(ForceIoService& service) : service_(service) {}

    // One scan; the events of its words merged (at most one of each kind per scan).
    StepResult scan(const RawCounts& raw) {
        std::array<std::uint16_t, kWordsPerScan> words{};
        encoder_.scan(raw, kChannelExcitation, 0, words);
        StepResult merged{};
        for (std::size_t i = 0; i < words.size(); ++i) {
            if (i != 0) {  // a value's word
                now_ += service_.config().frame_period;
            }
            merge(merged, service_.push_word(words[i], now_));
        }
        merge(merged, service_.poll(now_));
        return merged;
    }

    StepResult scan(const Wrench& forces) { return scan(counts_for(forces)); }

    hal::Microseconds now() const { return now_; }
    void advance(hal::Microseconds by) { now_ += by; }

  private:
    ForceIoService& service_;
    Jr3Encoder encoder_{};
    hal::Microseconds now_ = 0;
};

}  // namespace mitpar::firmware::force_io::testing

#pragma once
// The JR3 six-axis force sensor (thesis §3.1.3): rated ±25 lb Fx, Fy, ±50 lb Fz, ±50 in·lb
// moments; 15-bit converters, ±16384 counts = full scale; noise ±0.006 lb; the default
// 163 Hz filter; offsets that the reset before each assembly removes, and a slow drift that
// stays within a band about the initial offsets (a thermal drift swings back; one that grows
// without end is a broken gauge, which no operator can reset away).
// The sensor reports its raw, coupled strain channels: the true wrench is mixed through the
// inverse of the decoupling matrix that the force/IO image applies
// (firmware/force_io/decoupling.hpp), then offset, filtered, noised, converted and
// saturated. Its output is the word stream of firmware/force_io/jr3_stream.hpp, made by
// the firmware's own encoder: the stream has one definition, and the plant and the image
// cannot drift apart.

#include <array>
#include <cstdint>
#include <span>

#include "firmware/force_io/decoupling.hpp"
#include "firmware/force_io/jr3_stream.hpp"
#include "host_sim/plant/rng.hpp"

namespace mitpar::plant {

inline constexpr int kJr3Channels = 6;
// Converter ends in raw counts (15 bits left-aligned in 16: a step of 2 counts).
inline constexpr std::int32_t kJr3CountMin = -16384;
inline constexpr std::int32_t kJr3CountMax = 16382;

using Wrench6 = std::array<double, kJr3Channels>;  // Fx Fy Fz (lb), Mx My Mz (in·lb)
using Jr3Words = std::array<std::uint16_t, firmware::force_io::kWordsPerScan>;

struct Jr3Params {
    Wrench6 full_scale{25.0, 25.0, 50.0, 50.0, 50.0, 50.0};
    Wrench6 noise_sigma{0.003, 0.003, 0.003, 0.003, 0.003, 0.003};  // ±0.006 at 2 sigma
    double cutoff_hz = 163.0;
    double offset_max = 0.5;             // initial offsets drawn uniformly in ±this (lb, in·lb)
    double drift_max_per_s = 0.01 / 60;  // drift rates drawn uniformly in ±this
    double drift_band = 2.0;             // the drift turns back at ±this from the initial offsets
    // The calibration sheet's matrix, in the firmware's convention: decoupled counts =
    // matrix × raw counts.
    firmware::force_io::DecouplingMatrix decoupling = default_decoupling();
    // Excitation counts sent as the scan's auxiliary value (the real value is not known).
    std::int16_t excitation_counts = 12000;
    static firmware::force_io::DecouplingMatrix
    default_decoupling();  // identity + few % cross-talk
    // What the force/IO image is configured with for this sensor.
    firmware::force_io::Jr3Calibration calibration() const;
};

class Jr3Sensor {
  public:
    Jr3Sensor(const Jr3Params& params, std::uint64_t seed);

    // Advances the sensor by dt with the true wrench at the sensor frame and sends one scan.
    void step(double dt, const Wrench6& wrench);
    // The raw coupled counts of the latest scan, as sensed (even: the 15-bit step).
    const firmware::force_io::RawCounts& counts() const { return counts_; }
    // The latest scan on the wire: its header, channels 1-6, then the excitation value.
    const Jr3Words& words() const { return words_; }
    const Jr3Params& params() const { return p_; }

  private:
    using Matrix6 = std::array<std::array<double, kJr3Channels>, kJr3Channels>;

    Jr3Params p_;
    Rng rng_;
    Matrix6 coupling_{};  // inverse of the decoupling matrix
    Wrench6 offset_{};
    Wrench6 initial_offset_{};
    Wrench6 drift_{};
    Wrench6 noise_counts_{};  // noise sigma in counts: (sigma / full scale) * counts
    Wrench6 filtered_{};      // counts
    double alpha_dt_ = -1.0;
    double alpha_ = 1.0;
    bool primed_ = false;
    firmware::force_io::RawCounts counts_{};
    firmware::force_io::Jr3Encoder encoder_{};
    Jr3Words words_{};
};

}  // namespace mitpar::plant

#pragma once
// The JR3 six-axis force sensor (thesis §3.1.3): rated ±25 lb Fx, Fy, ±50 lb Fz, ±50 in·lb
// moments; 15-bit converters, "±16384 = full scale" so one count is 0.0015 lb on Fx (the
// thesis' resolution); noise ±0.006 lb; the default 163 Hz filter; offsets that the tare
// before each assembly removes, and a slow drift. The sensor reports its raw, coupled strain
// channels: the true wrench is mixed through the inverse of the decoupling matrix that the
// force/IO image applies (boards-research.md §5.2), then offset, filtered, noised, converted
// and saturated.

#include <array>
#include <cstdint>

#include "host_sim/plant/jr3_frame.hpp"
#include "host_sim/plant/rng.hpp"

namespace mitpar::plant {

using Wrench6 = std::array<double, kJr3Channels>;  // Fx Fy Fz (lb), Mx My Mz (in·lb)
using Matrix6 = std::array<std::array<double, kJr3Channels>, kJr3Channels>;

struct Jr3Params {
    Wrench6 full_scale{25.0, 25.0, 50.0, 50.0, 50.0, 50.0};
    Wrench6 noise_sigma{0.003, 0.003, 0.003, 0.003, 0.003, 0.003};  // ±0.006 at 2 sigma
    double cutoff_hz = 163.0;
    double offset_max = 0.5;             // initial offsets drawn uniformly in ±this (lb, in·lb)
    double drift_max_per_s = 0.01 / 60;  // drift rates drawn uniformly in ±this
    Matrix6 decoupling = default_decoupling();
    static Matrix6 default_decoupling();  // identity plus a few % of cross-talk, fixed
};

class Jr3Sensor {
  public:
    Jr3Sensor(const Jr3Params& params, std::uint64_t seed);

    // Advances the sensor by dt with the true wrench at the sensor frame.
    void step(double dt, const Wrench6& wrench);
    const Jr3Frame& frame() const { return frame_; }
    const Jr3Params& params() const { return p_; }

  private:
    Jr3Params p_;
    Rng rng_;
    Matrix6 coupling_{};  // inverse of the decoupling matrix
    Wrench6 offset_{};
    Wrench6 drift_{};
    Wrench6 filtered_{};
    double alpha_dt_ = -1.0;
    double alpha_ = 1.0;
    bool primed_ = false;
    Jr3Frame frame_{};
};

// Reference decoding (what the force/IO image does): counts to channel units, decoupling,
// tare. Used by the plant's tests and the probe; the firmware has its own.
class Jr3Decoder {
  public:
    explicit Jr3Decoder(const Jr3Params& params) : p_(params) {}
    Wrench6 decode(const Jr3Frame& frame) const;  // tared wrench
    void tare(const Wrench6& untared_mean) { tare_ = untared_mean; }
    Wrench6 decode_untared(const Jr3Frame& frame) const;

  private:
    Jr3Params p_;
    Wrench6 tare_{};
};

bool invert6(const Matrix6& m, Matrix6& out);

}  // namespace mitpar::plant

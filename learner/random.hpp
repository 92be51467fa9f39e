#pragma once

#include <cstdint>

namespace mitpar::learner {

// xoshiro128** (32-bit operations only, cheap on the 68020), seeded through a
// splitmix-style mixer so that nearby seeds give unrelated streams.
class Random {
  public:
    explicit Random(std::uint64_t seed);

    std::uint32_t next_u32();
    // Uniform in [0, 1) with 53 random bits.
    double uniform();
    // The thesis' random_plus_or_minus_one().
    int plus_or_minus_one();
    // Gaussian with mean 0 and deviation `sigma`, tails clipped (clamped) at
    // ±clip_sigmas·sigma — §2.4.1 uses 2σ for the initial errors.
    double clipped_gaussian(double sigma, double clip_sigmas = 2.0);

  private:
    std::uint32_t s_[4];
};

}  // namespace mitpar::learner

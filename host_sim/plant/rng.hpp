#pragma once
// Deterministic random numbers for the plant. std::normal_distribution is implementation
// defined, so the Gaussian is computed here: same seed, same numbers on every compiler.

#include <cstdint>

namespace mitpar::plant {

class Rng {
  public:
    explicit Rng(std::uint64_t seed);

    std::uint64_t next_u64();
    double uniform();                      // [0, 1)
    double uniform(double lo, double hi);  // [lo, hi)
    double gaussian();                     // N(0, 1), Marsaglia polar method
    // N(0, sigma) with the tails beyond ±2 sigma redrawn (thesis §2.4.1: "a Gaussian
    // distribution with the tails clipped at 2 sigma").
    double clipped_gaussian(double sigma);

  private:
    std::uint64_t s_[4];
    double spare_ = 0.0;
    bool has_spare_ = false;
};

// Derives independent seeds for the plant's parts from one user seed.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream);

}  // namespace mitpar::plant

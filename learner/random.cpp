#include "learner/random.hpp"

#include <cmath>

namespace mitpar::learner {

namespace {

std::uint32_t rotl(std::uint32_t x, int k) {
    return (x << k) | (x >> (32 - k));
}

std::uint32_t mix32(std::uint32_t z) {
    z = (z ^ (z >> 16)) * 0x85ebca6bu;
    z = (z ^ (z >> 13)) * 0xc2b2ae35u;
    return z ^ (z >> 16);
}

}  // namespace

Random::Random(std::uint64_t seed) {
    std::uint32_t x =
        static_cast<std::uint32_t>(seed) ^ mix32(static_cast<std::uint32_t>(seed >> 32));
    for (std::uint32_t& s : s_) {
        x += 0x9e3779b9u;
        s = mix32(x);
    }
    // The all-zero state is the one state xoshiro cannot leave.
    if ((s_[0] | s_[1] | s_[2] | s_[3]) == 0) {
        s_[0] = 1;
    }
}

std::uint32_t Random::next_u32() {
    const std::uint32_t result = rotl(s_[1] * 5u, 7) * 9u;
    const std::uint32_t t = s_[1] << 9;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 11);
    return result;
}

double Random::uniform() {
    const double high = static_cast<double>(next_u32() >> 5);  // 27 bits
    const double low = static_cast<double>(next_u32() >> 6);   // 26 bits
    return (high * 67108864.0 + low) / 9007199254740992.0;
}

int Random::plus_or_minus_one() {
    return (next_u32() & 0x80000000u) != 0 ? 1 : -1;
}

double Random::clipped_gaussian(double sigma, double clip_sigmas) {
    // Box-Muller; 1 - u keeps the logarithm's argument in (0, 1].
    const double u1 = 1.0 - uniform();
    const double u2 = uniform();
    constexpr double kTwoPi = 6.283185307179586476925;
    double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
    if (z > clip_sigmas) {
        z = clip_sigmas;
    }
    if (z < -clip_sigmas) {
        z = -clip_sigmas;
    }
    return z * sigma;
}

}  // namespace mitpar::learner

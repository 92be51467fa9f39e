// JR3: frame format, counts, saturation, tare, noise.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/plant/jr3_frame.hpp"
#include "host_sim/plant/jr3_sensor.hpp"

namespace mitpar::plant {
namespace {

TEST(Jr3Frame, RoundTripAndCorruption) {
    Jr3Frame f;
    f.sequence = 0xABC;
    f.counts = {-16384, 16383, 0, -1, 1234, -4321};
    f.saturated = 0x21;
    auto w = serialise(f);
    Jr3Frame back;
    ASSERT_EQ(parse(w, back), Jr3ParseError::kOk);
    EXPECT_EQ(back.sequence, f.sequence);
    EXPECT_EQ(back.counts, f.counts);
    EXPECT_EQ(back.saturated, f.saturated);
    w[3] ^= 0x0004;
    EXPECT_EQ(parse(w, back), Jr3ParseError::kBadChecksum);
    w = serialise(f);
    w[0] &= 0x7FFF;
    EXPECT_EQ(parse(w, back), Jr3ParseError::kBadHeader);
}

Jr3Params quiet() {
    Jr3Params p;
    p.noise_sigma = {};
    p.offset_max = 0.0;
    p.drift_max_per_s = 0.0;
    return p;
}

TEST(Jr3Sensor, ResolutionFilterAndSaturation) {
    Jr3Sensor s(quiet(), 1);
    Jr3Decoder dec(quiet());
    for (int i = 0; i < 200; ++i) {
        s.step(1e-3, {1.0, 0.0, -2.0, 0.0, 3.0, 0.0});
    }
    const Wrench6 w = dec.decode(s.frame());
    EXPECT_NEAR(w[0], 1.0, 25.0 / 16384.0 * 1.5);  // one count is 0.0015 lb on Fx
    EXPECT_NEAR(w[2], -2.0, 50.0 / 16384.0 * 1.5);
    EXPECT_NEAR(w[4], 3.0, 50.0 / 16384.0 * 1.5);
    EXPECT_EQ(s.frame().saturated, 0);
    // 163 Hz one-pole: after one 1 ms step of a new value the output is ~64% there.
    Jr3Sensor s2(quiet(), 1);
    s2.step(1e-3, {});
    s2.step(1e-3, {10.0, 0, 0, 0, 0, 0});
    const double first = Jr3Decoder(quiet()).decode(s2.frame())[0];
    EXPECT_NEAR(first, 10.0 * (1.0 - std::exp(-2.0 * 3.14159265 * 163.0 * 1e-3)), 0.1);
    Jr3Sensor s3(quiet(), 1);
    s3.step(1e-3, {30.0, 0, 0, 0, 0, 0});  // beyond ±25 lb
    EXPECT_NE(s3.frame().saturated & 1, 0);
}

TEST(Jr3Sensor, TaredNoLoadReadsZeroWithinNoise) {
    const Jr3Params p;  // default offsets, drift and noise
    Jr3Sensor s(p, 7);
    Jr3Decoder dec(p);
    Wrench6 mean{};
    const int n = 100;
    for (int i = 0; i < n; ++i) {
        s.step(1e-3, {});
        const Wrench6 w = dec.decode_untared(s.frame());
        for (int c = 0; c < kJr3Channels; ++c) {
            mean[c] += w[c] / n;
        }
    }
    EXPECT_GT(std::fabs(mean[0]) + std::fabs(mean[2]), 0.01);  // there were offsets
    dec.tare(mean);
    for (int i = 0; i < 500; ++i) {
        s.step(1e-3, {});
        const Wrench6 w = dec.decode(s.frame());
        for (int c = 0; c < kJr3Channels; ++c) {
            EXPECT_LT(std::fabs(w[c]), 0.006 * 2.5) << c;  // ±0.006 lb noise, a few counts
        }
    }
}

TEST(Jr3Sensor, SameSeedSameFrames) {
    Jr3Sensor a(Jr3Params{}, 3);
    Jr3Sensor b(Jr3Params{}, 3);
    for (int i = 0; i < 50; ++i) {
        a.step(1e-3, {0.5, 0, 1.0, 0, 0.2, 0});
        b.step(1e-3, {0.5, 0, 1.0, 0, 0.2, 0});
        EXPECT_EQ(a.frame().counts, b.frame().counts);
    }
}

}  // namespace
}  // namespace mitpar::plant

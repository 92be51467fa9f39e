// JR3: the plant's scan on the wire (the firmware's stream), counts, saturation, tare, noise.
#include <gtest/gtest.h>

#include <cmath>

#include "firmware/force_io/decoupling.hpp"
#include "firmware/force_io/jr3_stream.hpp"
#include "host_sim/plant/jr3_reader.hpp"
#include "host_sim/plant/jr3_sensor.hpp"

namespace mitpar::plant {
namespace {

namespace fio = firmware::force_io;

Jr3Params quiet() {
    Jr3Params p;
    p.noise_sigma = {};
    p.offset_max = 0.0;
    p.drift_max_per_s = 0.0;
    return p;
}

// The plant's words through the firmware's decoder, scan after scan: every channel arrives
// with the count the plant sensed, numbered frames without a gap, and (identity
// decoupling) the firmware's forces are the plant's wrench to within one 15-bit step.
TEST(Jr3Sensor, WordsReachTheFirmwareDecoderAsSensed) {
    Jr3Params p = Jr3Params{};  // noise, offsets and drift on: any counts must survive
    p.decoupling = fio::identity_matrix();
    Jr3Sensor sensor(p, 5);
    fio::Jr3Decoder decoder;
    const fio::Jr3Calibration cal = p.calibration();
    const int scans = 40;  // > 16 frames: the rolling counter wraps several times
    for (int k = 0; k < scans; ++k) {
        const double s = 0.1 * k;
        const Wrench6 w{-12.0 + s, 3.0 - s, 40.0 - 2 * s, -7.5, 20.0 + s, -44.0};
        sensor.step(1e-3, w);
        int samples = 0;
        for (const std::uint16_t word : sensor.words()) {
            samples += decoder.push(word) == fio::DecodeOutcome::kSample ? 1 : 0;
        }
        ASSERT_EQ(samples, 1) << "scan " << k;
        EXPECT_EQ(decoder.sample(), sensor.counts()) << "scan " << k;
        EXPECT_EQ(decoder.excitation(), p.excitation_counts);
        const fio::Wrench f = fio::decouple(cal, decoder.sample());
        for (int i = 0; i < kJr3Channels; ++i) {
            const double step = 2.0 * p.full_scale[i] / 16384.0;
            // Noise ±0.006, offsets up to 0.5 and one step of quantisation.
            EXPECT_NEAR(f[i], w[i], 0.5 + 0.01 + step) << "scan " << k << " channel " << i;
        }
    }
    EXPECT_EQ(decoder.counters().samples, static_cast<std::uint32_t>(scans));
    EXPECT_EQ(decoder.counters().frames, static_cast<std::uint32_t>(scans * 7));
    EXPECT_EQ(decoder.counters().missed_frames, 0u);
    EXPECT_EQ(decoder.counters().sync_losses, 0u);
}

// With cross-talk, the firmware's decoupling (configured from the same calibration sheet)
// undoes the sensor's coupling.
TEST(Jr3Sensor, CrossTalkIsUndoneByTheFirmwareDecoupling) {
    const Jr3Params p = quiet();
    Jr3Sensor sensor(p, 1);
    Jr3Reader reader(p);
    const Wrench6 w{10.0, -5.0, 30.0, 4.0, -25.0, 12.0};
    for (int i = 0; i < 50; ++i) {
        sensor.step(1e-3, w);
        ASSERT_TRUE(reader.read(sensor.words()));
    }
    const Wrench6 got = reader.wrench();
    for (int i = 0; i < kJr3Channels; ++i) {
        // The raw counts differ from the decoupled ones by the cross-talk...
        EXPECT_GT(std::fabs(sensor.counts()[i] - w[i] / p.full_scale[i] * 16384.0), 4.0) << i;
        // ...which decoupling removes, to a few 15-bit steps.
        EXPECT_NEAR(got[i], w[i], 4.0 * p.full_scale[i] / 16384.0) << i;
    }
}

TEST(Jr3Sensor, ResolutionFilterAndSaturation) {
    Jr3Params p = quiet();
    p.decoupling = fio::identity_matrix();
    Jr3Sensor s(p, 1);
    Jr3Reader r(p);
    for (int i = 0; i < 200; ++i) {
        s.step(1e-3, {1.0, 0.0, -2.0, 0.0, 3.0, 0.0});
        r.read(s.words());
    }
    for (const std::int16_t c : s.counts()) {
        EXPECT_EQ(c % 2, 0);  // the 15-bit step
    }
    const Wrench6 w = r.wrench();
    EXPECT_NEAR(w[0], 1.0, 25.0 / 16384.0 * 1.01);  // one step is 0.003 lb on Fx
    EXPECT_NEAR(w[2], -2.0, 50.0 / 16384.0 * 1.01);
    EXPECT_NEAR(w[4], 3.0, 50.0 / 16384.0 * 1.01);
    // 163 Hz one-pole: after one 1 ms step of a new value the output is ~64% there.
    Jr3Sensor s2(p, 1);
    Jr3Reader r2(p);
    s2.step(1e-3, {});
    s2.step(1e-3, {10.0, 0, 0, 0, 0, 0});
    r2.read(s2.words());
    EXPECT_NEAR(r2.wrench()[0], 10.0 * (1.0 - std::exp(-2.0 * 3.14159265 * 163.0 * 1e-3)), 0.1);
    // Beyond ±25 lb the channel stops at the converter's end, where the firmware's
    // overload monitor sees saturation.
    Jr3Sensor s3(p, 1);
    s3.step(1e-3, {30.0, 0, 0, 0, -60.0, 0});
    EXPECT_EQ(s3.counts()[0], kJr3CountMax);
    EXPECT_EQ(s3.counts()[4], kJr3CountMin);
}

TEST(Jr3Sensor, TaredNoLoadReadsZeroWithinNoise) {
    const Jr3Params p;  // default offsets, drift and noise
    Jr3Sensor s(p, 7);
    Jr3Reader r(p);
    Wrench6 mean{};
    const int n = 100;
    for (int i = 0; i < n; ++i) {
        s.step(1e-3, {});
        r.read(s.words());
        const Wrench6 w = r.untared();
        for (int c = 0; c < kJr3Channels; ++c) {
            mean[c] += w[c] / n;
        }
    }
    EXPECT_GT(std::fabs(mean[0]) + std::fabs(mean[2]), 0.01);  // there were offsets
    r.tare(mean);
    for (int i = 0; i < 500; ++i) {
        s.step(1e-3, {});
        r.read(s.words());
        const Wrench6 w = r.wrench();
        for (int c = 0; c < kJr3Channels; ++c) {
            EXPECT_LT(std::fabs(w[c]), 0.006 * 2.5 + 0.006) << c;  // ±0.006 lb noise, a step
        }
    }
}

// Over days of simulated time the drift wanders but stays within its band about the
// initial offsets, turning back at its edges: a series of any length keeps a sensor the
// firmware's tare can zero.
TEST(Jr3Sensor, DriftStaysWithinItsBand) {
    Jr3Params p = quiet();
    p.decoupling = fio::identity_matrix();
    p.offset_max = 0.5;
    p.drift_max_per_s = 0.01;
    Jr3Sensor sensor(p, 11);
    const fio::Jr3Calibration cal = p.calibration();
    Wrench6 lowest{};
    Wrench6 highest{};
    lowest.fill(1e9);
    highest.fill(-1e9);
    for (int k = 0; k < 400; ++k) {
        sensor.step(1000.0, Wrench6{});  // 400,000 s: unbounded, 4,000 lb at the top rate
        const fio::Wrench f = fio::decouple(cal, sensor.counts());
        for (int i = 0; i < kJr3Channels; ++i) {
            lowest[i] = std::fmin(lowest[i], f[i]);
            highest[i] = std::fmax(highest[i], f[i]);
        }
    }
    for (int i = 0; i < kJr3Channels; ++i) {
        const double step = 2.0 * p.full_scale[i] / 16384.0;
        EXPECT_LE(std::fabs(lowest[i]), p.offset_max + p.drift_band + step) << "channel " << i;
        EXPECT_LE(std::fabs(highest[i]), p.offset_max + p.drift_band + step) << "channel " << i;
        EXPECT_GE(highest[i] - lowest[i], p.drift_band) << "channel " << i << " did not drift";
    }
}

TEST(Jr3Sensor, SameSeedSameWords) {
    Jr3Sensor a(Jr3Params{}, 3);
    Jr3Sensor b(Jr3Params{}, 3);
    for (int i = 0; i < 50; ++i) {
        a.step(1e-3, {0.5, 0, 1.0, 0, 0.2, 0});
        b.step(1e-3, {0.5, 0, 1.0, 0, 0.2, 0});
        EXPECT_EQ(a.words(), b.words());
    }
}

}  // namespace
}  // namespace mitpar::plant

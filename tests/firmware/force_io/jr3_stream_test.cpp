#include "firmware/force_io/jr3_stream.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <vector>

namespace mitpar::firmware::force_io {
namespace {

constexpr RawCounts kFirst{100, -200, 300, -400, 500, -16384};
constexpr RawCounts kSecond{1000, 2000, -3000, 4000, -5000, 16382};

std::vector<std::uint16_t> scan_words(Jr3Encoder& encoder, const RawCounts& raw,
                                      std::uint8_t aux_channel = kChannelExcitation,
                                      std::int16_t aux_value = 0) {
    std::vector<std::uint16_t> words(kWordsPerScan);
    EXPECT_EQ(encoder.scan(raw, aux_channel, aux_value, words), kWordsPerScan);
    return words;
}

// Feeds the words; returns the samples completed, in order.
std::vector<RawCounts> feed(Jr3Decoder& decoder, const std::vector<std::uint16_t>& words) {
    std::vector<RawCounts> samples;
    for (const std::uint16_t word : words) {
        if (decoder.push(word) == DecodeOutcome::kSample) {
            samples.push_back(decoder.sample());
        }
    }
    return samples;
}

std::vector<std::uint16_t> join(std::vector<std::uint16_t> a, const std::vector<std::uint16_t>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

TEST(Jr3Header, EveryChannelAndCounterEncodesAValidHeaderThatDecodesBack) {
    for (unsigned channel = 0; channel < 16; ++channel) {
        for (unsigned counter = 0; counter < 16; ++counter) {
            const std::uint16_t header = encode_header(static_cast<std::uint8_t>(channel),
                                                       static_cast<std::uint8_t>(counter));
            EXPECT_TRUE(is_valid_header(header)) << channel << " " << counter;
            EXPECT_EQ(header >> 12, kSyncPattern);
            EXPECT_EQ(header_channel(header), channel);
            EXPECT_EQ(header_counter(header), counter);
        }
    }
}

TEST(Jr3Parity, EvenParityMeansAnEvenNumberOfOnesForEveryWord) {
    for (unsigned word = 0; word <= 0xFFFF; ++word) {
        ASSERT_EQ(has_even_parity(static_cast<std::uint16_t>(word)), std::popcount(word) % 2 == 0)
            << word;
    }
}

TEST(Jr3Header, AnySingleFlippedBitIsRejectedOrNoLongerAHeader) {
    const std::uint16_t header = encode_header(3, 9);
    for (unsigned bit = 0; bit < 16; ++bit) {
        EXPECT_FALSE(is_valid_header(static_cast<std::uint16_t>(header ^ (1U << bit)))) << bit;
    }
}

TEST(Jr3Data, DataWordsNeverLookLikeHeaders) {
    for (int value = -32768; value <= 32767; value += 7) {
        const std::uint16_t word = encode_data(static_cast<std::int16_t>(value));
        EXPECT_FALSE(is_header_word(word));
        EXPECT_LE(value - decode_data(word), 1);
        EXPECT_GE(value - decode_data(word), 0);
    }
}

TEST(Jr3Encoder, ScanIsChannelsOneToSixThenTheAuxiliaryWithRollingCounter) {
    Jr3Encoder encoder;
    for (int s = 0; s < 3; ++s) {
        const auto words =
            scan_words(encoder, kFirst, kChannelCalibration, calibration_value(5, 0xAB));
        for (std::size_t f = 0; f < kFramesPerScan; ++f) {
            const std::uint16_t header = words[2 * f];
            ASSERT_TRUE(is_valid_header(header));
            EXPECT_EQ(header_channel(header), f < kRawChannels ? f + 1 : kChannelCalibration);
            EXPECT_EQ(header_counter(header), (s * kFramesPerScan + f) % kCounterModulo);
        }
    }
}

TEST(Jr3Decoder, RoundTripsEncoderWords) {
    Jr3Encoder encoder;
    Jr3Decoder decoder;
    const auto first = scan_words(encoder, kFirst);  // encoded in stream order
    const auto second =
        scan_words(encoder, kSecond, kChannelCalibration, calibration_value(17, 0x5C));
    const auto samples = feed(decoder, join(first, second));
    ASSERT_EQ(samples.size(), 2U);
    EXPECT_EQ(samples[0], kFirst);
    EXPECT_EQ(samples[1], kSecond);
    EXPECT_EQ(decoder.calibration(), calibration_value(17, 0x5C));
    const Jr3StreamCounters& counters = decoder.counters();
    EXPECT_EQ(counters.frames, 2 * kFramesPerScan);
    EXPECT_EQ(counters.samples, 2U);
    EXPECT_EQ(counters.sync_losses, 0U);
    EXPECT_EQ(counters.missed_frames, 0U);
    EXPECT_EQ(counters.discarded_words, 0U);
}

TEST(Jr3Decoder, CounterWrapsWithoutCountingMissedFrames) {
    Jr3Encoder encoder;
    Jr3Decoder decoder;
    std::vector<std::uint16_t> words;
    for (int s = 0; s < 10; ++s) {  // 70 frames: the counter wraps four times
        words = join(words, scan_words(encoder, kFirst));
    }
    EXPECT_EQ(feed(decoder, words).size(), 10U);
    EXPECT_EQ(decoder.counters().missed_frames, 0U);
}

TEST(Jr3Decoder, StartingMidFrameDiscardsTheDataWordWithoutASyncLoss) {
    Jr3Encoder encoder;
    Jr3Decoder decoder;
    auto words = scan_words(encoder, kFirst);
    words.erase(words.begin());  // the port opened after channel 1's header
    const auto samples = feed(decoder, join(words, scan_words(encoder, kSecond)));
    ASSERT_EQ(samples.size(), 1U);
    EXPECT_EQ(samples[0], kSecond);
    EXPECT_EQ(decoder.counters().sync_losses, 0U);
    EXPECT_EQ(decoder.counters().discarded_words, 1U);
}

// Word index of channel c's header (c = 1-6) within a scan.
constexpr std::size_t header_index(std::size_t channel) {
    return 2 * (channel - 1);
}

struct Losses {
    std::uint32_t sync_losses;
    std::uint32_t missed_frames;
    std::uint32_t discarded_words;
};

// A damaged first scan, then an intact one: only the intact sample may come out, with its
// channels where they belong, and the losses counted as expected.
void expect_recovery(Jr3Encoder& encoder, const std::vector<std::uint16_t>& damaged,
                     const Losses& expected) {
    Jr3Decoder decoder;
    const auto intact = scan_words(encoder, kSecond);
    const auto samples = feed(decoder, join(damaged, intact));
    ASSERT_EQ(samples.size(), 1U);
    EXPECT_EQ(samples[0], kSecond);
    const Jr3StreamCounters& counters = decoder.counters();
    EXPECT_EQ(counters.sync_losses, expected.sync_losses);
    EXPECT_EQ(counters.missed_frames, expected.missed_frames);
    EXPECT_EQ(counters.discarded_words, expected.discarded_words);
}

TEST(Jr3Decoder, DroppedDataWordLosesThatSampleOnly) {
    Jr3Encoder encoder;
    auto damaged = scan_words(encoder, kFirst);
    damaged.erase(damaged.begin() + header_index(3) + 1);  // Fz's data word
    expect_recovery(encoder, damaged, Losses{1, 1, 0});
}

TEST(Jr3Decoder, DroppedHeaderWordIsFoundByTheCounterGap) {
    Jr3Encoder encoder;
    auto damaged = scan_words(encoder, kFirst);
    damaged.erase(damaged.begin() + header_index(5));  // My's header: its data is orphaned
    expect_recovery(encoder, damaged, Losses{1, 1, 1});
}

TEST(Jr3Decoder, GarbledHeaderIsDiscardedWithItsData) {
    Jr3Encoder encoder;
    auto damaged = scan_words(encoder, kFirst);
    damaged[header_index(2)] ^= 0x0100;  // one bit of Fy's channel: would read as Fz
    expect_recovery(encoder, damaged, Losses{1, 1, 2});
}

TEST(Jr3Decoder, DataWordWithBitZeroSetCountsOneSyncLoss) {
    Jr3Encoder encoder;
    auto damaged = scan_words(encoder, kFirst);
    damaged[header_index(4) + 1] |= 1U;  // Mx's data now looks like a (bad) header
    expect_recovery(encoder, damaged, Losses{1, 1, 1});
}

TEST(Jr3Decoder, WholeLostFramesAreCountedFromTheGapWithoutASyncLoss) {
    Jr3Encoder encoder;
    auto damaged = scan_words(encoder, kFirst);
    damaged.erase(damaged.begin() + header_index(2), damaged.begin() + header_index(5));
    expect_recovery(encoder, damaged, Losses{0, 3, 0});  // Fy, Fz, Mx frames gone
}

TEST(Jr3Decoder, ALossDropsThePartSampleAndCountsIt) {
    Jr3Encoder encoder;
    Jr3Decoder decoder;
    auto damaged = scan_words(encoder, kFirst);
    damaged.erase(damaged.begin() + header_index(3) + 1);
    const auto intact = scan_words(encoder, kSecond);
    feed(decoder, join(damaged, intact));
    EXPECT_EQ(decoder.counters().incomplete_samples, 1U);
    EXPECT_EQ(decoder.counters().frames, 2 * kFramesPerScan - 1);
    EXPECT_EQ(decoder.counters().samples, 1U);
}

}  // namespace
}  // namespace mitpar::firmware::force_io

#include "firmware/force_io/jr3_stream.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <functional>
#include <vector>

namespace mitpar::firmware::force_io {
namespace {

constexpr RawCounts kFirst{100, -200, 300, -400, 500, -16384};
constexpr RawCounts kSecond{1000, 2000, -3000, 4000, -5000, 16382};
constexpr RawCounts kThird{-10, 20, -30, 40, -50, 60};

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

TEST(Jr3Encoder, ScanIsAHeaderThenChannelsOneToSixThenTheAuxiliary) {
    Jr3Encoder encoder;
    for (unsigned s = 0; s < 20; ++s) {  // the counter wraps at 16
        const auto words =
            scan_words(encoder, kFirst, kChannelCalibration, calibration_value(5, 0xAB));
        ASSERT_EQ(words.size(), 8U);
        ASSERT_TRUE(is_valid_header(words[0]));
        EXPECT_EQ(header_channel(words[0]), kChannelCalibration);
        EXPECT_EQ(header_counter(words[0]), s % kCounterModulo);
        for (std::size_t c = 0; c < kRawChannels; ++c) {
            EXPECT_FALSE(is_header_word(words[1 + c]));
            EXPECT_EQ(decode_data(words[1 + c]), kFirst[c] & ~1);
        }
        EXPECT_EQ(decode_data(words[7]), calibration_value(5, 0xAB));
    }
}

TEST(Jr3Decoder, RoundTripsEncoderWords) {
    Jr3Encoder encoder;
    Jr3Decoder decoder;
    const auto first = scan_words(encoder, kFirst, kChannelExcitation, 1234);
    const auto second =
        scan_words(encoder, kSecond, kChannelCalibration, calibration_value(17, 0x5C));
    const auto samples = feed(decoder, join(first, second));
    ASSERT_EQ(samples.size(), 2U);
    EXPECT_EQ(samples[0], kFirst);
    EXPECT_EQ(samples[1], kSecond);
    EXPECT_EQ(decoder.excitation(), 1234);
    EXPECT_EQ(decoder.calibration(), calibration_value(17, 0x5C));
    EXPECT_EQ(decoder.last_frame().channel, kChannelCalibration);
    EXPECT_EQ(decoder.last_frame().counter, 1U);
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
    for (int s = 0; s < 40; ++s) {  // the scan counter wraps twice
        words = join(words, scan_words(encoder, kFirst));
    }
    EXPECT_EQ(feed(decoder, words).size(), 40U);
    EXPECT_EQ(decoder.counters().missed_frames, 0U);
}

TEST(Jr3Decoder, StartingMidScanDiscardsItsDataWordsWithoutASyncLoss) {
    Jr3Encoder encoder;
    Jr3Decoder decoder;
    auto words = scan_words(encoder, kFirst);
    words.erase(words.begin(), words.begin() + 3);  // the port opened after Fy
    const auto samples = feed(decoder, join(words, scan_words(encoder, kSecond)));
    ASSERT_EQ(samples.size(), 1U);
    EXPECT_EQ(samples[0], kSecond);
    EXPECT_EQ(decoder.counters().sync_losses, 0U);
    EXPECT_EQ(decoder.counters().discarded_words, 5U);
}

// Word index of channel c's value (c = 1-6) within a scan; the auxiliary is word 7.
constexpr std::size_t value_index(std::size_t channel) {
    return channel;
}

struct Losses {
    std::uint32_t sync_losses;
    std::uint32_t missed_frames;
    std::uint32_t discarded_words;
};

// An intact scan, a damaged one, then another intact one: only the intact samples may
// come out, with their channels where they belong, and the losses counted as expected.
void expect_recovery(const std::function<void(std::vector<std::uint16_t>&)>& damage,
                     const Losses& expected) {
    Jr3Encoder encoder;
    Jr3Decoder decoder;
    const auto before = scan_words(encoder, kFirst);
    auto damaged = scan_words(encoder, kThird);
    damage(damaged);
    const auto after = scan_words(encoder, kSecond);
    const auto samples = feed(decoder, join(join(before, damaged), after));
    ASSERT_EQ(samples.size(), 2U);
    EXPECT_EQ(samples[0], kFirst);
    EXPECT_EQ(samples[1], kSecond);
    const Jr3StreamCounters& counters = decoder.counters();
    EXPECT_EQ(counters.sync_losses, expected.sync_losses);
    EXPECT_EQ(counters.missed_frames, expected.missed_frames);
    EXPECT_EQ(counters.discarded_words, expected.discarded_words);
}

TEST(Jr3Decoder, DroppedDataWordLosesThatScanWithoutShiftingValues) {
    // Mx..aux move up one place; the next header comes where the aux was due.
    expect_recovery([](auto& w) { w.erase(w.begin() + value_index(3)); }, Losses{1, 1, 0});
}

TEST(Jr3Decoder, DroppedHeaderLosesItsScanFoundByTheCounterGap) {
    // The orphaned data: one sync loss, seven words discarded, seven values missed.
    expect_recovery([](auto& w) { w.erase(w.begin()); }, Losses{1, 7, 7});
}

TEST(Jr3Decoder, GarbledHeaderIsDiscardedWithItsData) {
    // One bit of the auxiliary channel: the parity no longer holds.
    expect_recovery([](auto& w) { w[0] ^= 0x0100; }, Losses{1, 7, 8});
}

TEST(Jr3Decoder, DataWordWithBitZeroSetCountsOneSyncLoss) {
    // Mx's value now looks like a (bad) header: Mx, My, Mz and the aux are lost, and the
    // bad word and the three after it are discarded.
    expect_recovery([](auto& w) { w[value_index(4)] |= 1U; }, Losses{1, 4, 4});
}

TEST(Jr3Decoder, WholeLostScansAreCountedFromTheGapWithoutASyncLoss) {
    expect_recovery([](auto& w) { w.clear(); }, Losses{0, kFramesPerScan, 0});
}

TEST(Jr3Decoder, ALossDropsThePartScanAndCountsIt) {
    Jr3Encoder encoder;
    Jr3Decoder decoder;
    auto damaged = scan_words(encoder, kFirst);
    damaged.erase(damaged.begin() + value_index(3));
    const auto intact = scan_words(encoder, kSecond);
    const auto samples = feed(decoder, join(damaged, intact));
    ASSERT_EQ(samples.size(), 1U);
    EXPECT_EQ(samples[0], kSecond);
    EXPECT_EQ(decoder.counters().incomplete_samples, 1U);
    EXPECT_EQ(decoder.counters().frames, 2 * kFramesPerScan - 1);
    EXPECT_EQ(decoder.counters().samples, 1U);
}

}  // namespace
}  // namespace mitpar::firmware::force_io

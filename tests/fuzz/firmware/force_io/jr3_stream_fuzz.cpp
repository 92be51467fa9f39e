// The JR3 decoder on any word stream (16-bit words, big-endian): the counters add up
// (each word is a header, a value or discarded; a sample only after a whole scan), and a
// sample handed out is exactly the values of the scan that completed it, whatever came
// before. The first byte, when odd, runs the stream through the encoder's scans instead:
// then every scan is a sample with the values sent, and no sync is lost.
#include <cstddef>
#include <cstdint>

#include "firmware/force_io/jr3_stream.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace jr3 = mitpar::firmware::force_io;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0)
        return 0;
    jr3::Jr3Decoder decoder;
    const std::size_t count = (size - 1) / 2;
    auto word_at = [&](std::size_t i) {
        return static_cast<std::uint16_t>(data[1 + 2 * i] << 8 | data[2 + 2 * i]);
    };

    if ((data[0] & 1) != 0) {
        jr3::Jr3Encoder encoder;
        std::uint16_t words[jr3::kWordsPerScan];
        for (std::size_t at = 0; at + jr3::kFramesPerScan <= count; at += jr3::kFramesPerScan) {
            jr3::RawCounts raw{};
            for (std::size_t c = 0; c < jr3::kRawChannels; ++c)
                raw[c] = static_cast<std::int16_t>(word_at(at + c));
            const auto aux = static_cast<std::int16_t>(word_at(at + jr3::kRawChannels));
            MITPAR_FUZZ_CHECK(encoder.scan(raw, jr3::kChannelCalibration, aux, words) ==
                              jr3::kWordsPerScan);
            jr3::DecodeOutcome last = jr3::DecodeOutcome::kNone;
            for (const std::uint16_t w : words)
                last = decoder.push(w);
            MITPAR_FUZZ_CHECK(last == jr3::DecodeOutcome::kSample);
            for (std::size_t c = 0; c < jr3::kRawChannels; ++c)
                MITPAR_FUZZ_CHECK(decoder.sample()[c] ==
                                  jr3::decode_data(jr3::encode_data(raw[c])));
            MITPAR_FUZZ_CHECK(decoder.calibration() == jr3::decode_data(jr3::encode_data(aux)));
        }
        MITPAR_FUZZ_CHECK(decoder.counters().sync_losses == 0);
        MITPAR_FUZZ_CHECK(decoder.counters().missed_frames == 0);
        return 0;
    }

    std::uint32_t samples = 0;
    std::uint32_t frames = 0;
    // The scan's words since its header, to check each sample against.
    std::uint16_t scan[jr3::kWordsPerScan] = {};
    std::size_t in_scan = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const std::uint16_t w = word_at(i);
        if (jr3::is_valid_header(w)) {
            in_scan = 0;
        }
        if (in_scan < jr3::kWordsPerScan)
            scan[in_scan] = w;
        ++in_scan;
        const jr3::DecodeOutcome outcome = decoder.push(w);
        if (outcome != jr3::DecodeOutcome::kNone)
            ++frames;
        if (outcome == jr3::DecodeOutcome::kSample) {
            ++samples;
            MITPAR_FUZZ_CHECK(in_scan == jr3::kWordsPerScan);
            MITPAR_FUZZ_CHECK(jr3::is_valid_header(scan[0]));
            for (std::size_t c = 0; c < jr3::kRawChannels; ++c)
                MITPAR_FUZZ_CHECK(decoder.sample()[c] == jr3::decode_data(scan[1 + c]));
        }
        const jr3::Jr3StreamCounters& counters = decoder.counters();
        MITPAR_FUZZ_CHECK(counters.samples == samples);
        MITPAR_FUZZ_CHECK(counters.frames == frames);
        MITPAR_FUZZ_CHECK(counters.frames <= i + 1 && counters.discarded_words <= i + 1);
    }
    return 0;
}

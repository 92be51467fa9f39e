#include "host_sim/engine/jr3_words.hpp"

namespace mitpar::engine {

namespace jr3 = firmware::force_io;

Jr3SampleWords jr3_sample_words(const plant::Jr3Words& latest, std::uint8_t saturate_mask) {
    Jr3SampleWords words = latest;
    // A scan is its header, then channels 1-6 in order: channel c + 1 is word c + 1.
    for (unsigned channel = 0; channel < kJr3RawChannels; ++channel) {
        if ((saturate_mask & (1U << channel)) != 0) {
            words[channel + 1] = jr3::encode_data(static_cast<std::int16_t>(plant::kJr3CountMax));
        }
    }
    return words;
}

bool jr3_parse_sample(const Jr3SampleWords& words, Jr3Sample& sample) {
    jr3::Jr3Decoder decoder;
    bool complete = false;
    for (const std::uint16_t word : words) {
        complete = decoder.push(word) == jr3::DecodeOutcome::kSample || complete;
    }
    if (!complete) {
        return false;
    }
    sample.saturated = 0;
    for (unsigned channel = 0; channel < kJr3RawChannels; ++channel) {
        const std::int16_t counts = decoder.sample()[channel];
        sample.counts[channel] = counts;
        if (counts >= plant::kJr3CountMax || counts <= plant::kJr3CountMin) {
            sample.saturated = static_cast<std::uint8_t>(sample.saturated | (1U << channel));
        }
    }
    return true;
}

bool jr3_is_first_word(std::uint16_t word) {
    return jr3::is_valid_header(word);
}

}  // namespace mitpar::engine

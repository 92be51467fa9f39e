#include "host_sim/engine/jr3_words.hpp"

namespace mitpar::engine {

Jr3SampleWords jr3_sample_words(const plant::Jr3Frame& latest, std::uint8_t saturate_mask) {
    plant::Jr3Frame frame = latest;
    for (unsigned channel = 0; channel < kJr3RawChannels; ++channel) {
        if ((saturate_mask & (1U << channel)) != 0) {
            frame.counts[channel] = static_cast<std::int16_t>(plant::kJr3CountMax);
            frame.saturated = static_cast<std::uint8_t>(frame.saturated | (1U << channel));
        }
    }
    return plant::serialise(frame);
}

bool jr3_parse_sample(const Jr3SampleWords& words, Jr3Sample& sample) {
    plant::Jr3Frame frame;
    if (plant::parse(words, frame) != plant::Jr3ParseError::kOk) {
        return false;
    }
    sample.counts = frame.counts;
    sample.saturated = frame.saturated;
    return true;
}

bool jr3_is_first_word(std::uint16_t word) {
    return (word & 0xC000) == 0x8000;  // header: bit 15 set, bit 14 clear
}

}  // namespace mitpar::engine

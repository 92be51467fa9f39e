// The engine's one coupling to the JR3 word format: how a plant sensor sample becomes
// the words the MVME340 port hands to the force/IO board. Today this is the plant's own
// framing (host_sim/plant/jr3_frame.hpp); when the plant speaks the firmware's format
// (firmware/force_io/jr3_stream.hpp) only this file and its .cpp change.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "host_sim/plant/jr3_frame.hpp"

namespace mitpar::engine {

inline constexpr std::size_t kJr3WordsPerSample = plant::kJr3FrameWords;
inline constexpr unsigned kJr3RawChannels = plant::kJr3Channels;
using Jr3SampleWords = std::array<std::uint16_t, kJr3WordsPerSample>;

// The words of the sensor's latest sample. Channels set in saturate_mask read full scale
// with their saturation flag, as a sensor driven past its range reports them.
Jr3SampleWords jr3_sample_words(const plant::Jr3Frame& latest, std::uint8_t saturate_mask);

// For test images and tools: one sample back from its words; false if it does not parse.
struct Jr3Sample {
    std::array<std::int16_t, kJr3RawChannels> counts{};
    std::uint8_t saturated = 0;
};
bool jr3_parse_sample(const Jr3SampleWords& words, Jr3Sample& sample);
// True for the word that starts a sample (a reader finds the frame boundary with it).
bool jr3_is_first_word(std::uint16_t word);

}  // namespace mitpar::engine

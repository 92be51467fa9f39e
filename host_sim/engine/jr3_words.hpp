// The engine's one coupling to the JR3 word format: how a plant sensor scan becomes the
// words the MVME340 port hands to the force/IO board. The plant speaks the firmware's
// stream (firmware/force_io/jr3_stream.hpp, one scan per plant step); the engine only
// applies the saturation fault to it and offers a parser to test images and tools.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/force_io/jr3_stream.hpp"
#include "host_sim/plant/jr3_sensor.hpp"

namespace mitpar::engine {

inline constexpr std::size_t kJr3WordsPerSample = firmware::force_io::kWordsPerScan;
inline constexpr unsigned kJr3RawChannels = plant::kJr3Channels;
using Jr3SampleWords = std::array<std::uint16_t, kJr3WordsPerSample>;

// The words of the sensor's latest scan. Channels set in saturate_mask read the
// converter's positive end, as a sensor driven past its range reports them.
Jr3SampleWords jr3_sample_words(const plant::Jr3Words& latest, std::uint8_t saturate_mask);

// For test images and tools: one scan back from its words; false if it does not parse.
struct Jr3Sample {
    std::array<std::int16_t, kJr3RawChannels> counts{};
    std::uint8_t saturated = 0;  // channels at a converter end
};
bool jr3_parse_sample(const Jr3SampleWords& words, Jr3Sample& sample);
// True for the word that starts a scan (a reader finds the scan boundary with it).
bool jr3_is_first_word(std::uint16_t word);

}  // namespace mitpar::engine

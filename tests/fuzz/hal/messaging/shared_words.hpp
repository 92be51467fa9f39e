// Fuzz input as the words a peer left in shared memory: four bytes a word, big-endian.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mitpar::fuzz {

inline std::vector<std::uint32_t> words_of(const std::uint8_t* data, std::size_t size) {
    std::vector<std::uint32_t> words(size / 4);
    for (std::size_t i = 0; i < words.size(); ++i)
        words[i] = static_cast<std::uint32_t>(data[4 * i]) << 24 |
                   static_cast<std::uint32_t>(data[4 * i + 1]) << 16 |
                   static_cast<std::uint32_t>(data[4 * i + 2]) << 8 | data[4 * i + 3];
    return words;
}

}  // namespace mitpar::fuzz

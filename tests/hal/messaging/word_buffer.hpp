// Plain host memory standing in for a shared window in the tests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "hal/shared_window.hpp"

namespace mitpar::hal::messaging::test {

struct WordBuffer {
    explicit WordBuffer(std::size_t count) : words(count, 0xDEADBEEFu) {}
    hal::SharedWindow window() { return hal::SharedWindow{words.data(), words.size()}; }
    void flip(std::size_t word, unsigned bit) { words.at(word) ^= 1u << bit; }
    std::vector<std::uint32_t> words;
};

}  // namespace mitpar::hal::messaging::test

#pragma once

#include <cstdint>

#include "learner/state_space.hpp"

namespace mitpar::learner {

// A 5-index state key (the thesis' default state set).
inline StateKey key5(int a, int b, int c, int d, int e) {
    StateKey k;
    k.count = 5;
    k.index = {static_cast<std::int16_t>(a), static_cast<std::int16_t>(b),
               static_cast<std::int16_t>(c), static_cast<std::int16_t>(d),
               static_cast<std::int16_t>(e)};
    return k;
}

}  // namespace mitpar::learner

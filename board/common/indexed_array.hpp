// An array of N objects each made from its index, for drivers that take their board's
// number in the constructor (a card per axis pair, a bus per card): the count stays the
// board table's, never a list written out by hand.
#pragma once

#include <array>
#include <cstddef>
#include <utility>

namespace mitpar::board {

template <std::size_t N, class Make>
constexpr auto make_indexed_array(Make&& make) {
    return [&]<std::size_t... I>(std::index_sequence<I...>) {
        return std::array<decltype(make(0U)), N>{make(static_cast<unsigned>(I))...};
    }
    (std::make_index_sequence<N>{});
}

}  // namespace mitpar::board

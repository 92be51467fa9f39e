// This board's dual-ported RAM window as its own CPU sees it (board_table.hpp), and a
// window as a HAL shared window. Where each board's window answers on VMEbus is the
// cage's (board/cage/cage_table.hpp).
#pragma once

#include <cstddef>
#include <cstdint>

#include "board/ironics_iv3201a/board_table.hpp"
#include "hal/shared_window.hpp"

namespace mitpar::board::iv3201a {

struct WindowAddress {
    std::uint32_t base;
    std::uint32_t size;
};

// Our own window, as our CPU sees it.
constexpr WindowAddress local_dpram_window() {
    return {kDpramWindowBase, kDpramWindowSize};
}

// Only meaningful on the boards, where the address is a real local address.
inline hal::SharedWindow to_shared_window(WindowAddress window) {
    return {reinterpret_cast<volatile std::uint32_t*>(static_cast<std::uintptr_t>(window.base)),
            window.size / sizeof(std::uint32_t)};
}

}  // namespace mitpar::board::iv3201a

// Where the dual-ported RAM windows are: this board's own (local DRAM) and each
// board's as any board reaches it over VMEbus A24 (board_table.hpp holds the facts).
#pragma once

#include <cstddef>
#include <cstdint>

#include "board/ironics_iv3201a/board_table.hpp"
#include "hal/board_id.hpp"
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

// A board's window on VMEbus (A24 address).
constexpr WindowAddress vme_dpram_window(hal::BoardId board) {
    return {dpram::kA24Base[hal::index_of(board)], kDpramWindowSize};
}

// A board's window as our CPU reaches it through the A24 window.
constexpr WindowAddress peer_dpram_window(hal::BoardId board) {
    return {a24_local(vme_dpram_window(board).base), kDpramWindowSize};
}

// Only meaningful on the boards, where the address is a real local address.
inline hal::SharedWindow to_shared_window(WindowAddress window) {
    return {reinterpret_cast<volatile std::uint32_t*>(static_cast<std::uintptr_t>(window.base)),
            window.size / sizeof(std::uint32_t)};
}

}  // namespace mitpar::board::iv3201a

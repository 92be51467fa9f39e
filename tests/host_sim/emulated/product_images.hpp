// What the emulated-engine tests of the three product images share: where the board
// build left the images (MITPAR_M68K_BUILD_DIR, as tests/host_sim/emulated/CMakeLists.txt
// defines it), a failure that says so when they are missing, and what the tests read
// off the cage: the amplifiers, the heartbeats a learner `status` counted.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "board/cage/cage_table.hpp"
#include "hal/board_id.hpp"
#include "host_sim/engine/cage_model.hpp"

namespace mitpar::emulated::testing {

using hal::kBoards;

// Where ./mitpar firmware leaves the three images.
inline std::filesystem::path image_dir() {
    return std::filesystem::path(MITPAR_M68K_BUILD_DIR) / "firmware";
}

inline std::filesystem::path image_path(hal::BoardId board) {
    return image_dir() / (std::string(hal::to_string(board)) + ".srec");
}

inline bool images_built() {
    for (const hal::BoardId board : kBoards) {
        if (!std::filesystem::exists(image_path(board))) {
            ADD_FAILURE() << image_path(board)
                          << " is missing: cross-build the images first (./mitpar firmware)";
            return false;
        }
    }
    return true;
}

inline bool amplifiers_on(engine::CageModel& cage) {
    const std::uint16_t enables = board::cage::all_amplifier_enables();
    return (cage.dt1401().driven_lines() & enables) == enables;
}

// The last `heartbeats N` a learner `status` printed; -1 if none.
inline long learner_heartbeats(const std::string& console) {
    static const std::regex counter("heartbeats ([0-9]+)");
    long last = -1;
    for (auto it = std::sregex_iterator(console.begin(), console.end(), counter);
         it != std::sregex_iterator(); ++it) {
        last = std::stol((*it)[1].str());
    }
    return last;
}

}  // namespace mitpar::emulated::testing

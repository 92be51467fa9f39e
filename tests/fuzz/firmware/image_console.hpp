// A product image alone in the simulation's cage, its terminal typed at: the fuzz input
// is split into lines, each typed at the board's DUART and given a few simulated
// milliseconds to be answered. Every line ended by the operator is answered with the
// prompt last; the board's time does not stop (the image never hangs on its terminal).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "firmware/protocol/cell_channels.hpp"
#include "hal/messaging/shared_block.hpp"
#include "host_sim/engine/cage_model.hpp"
#include "host_sim/engine/image_runner.hpp"
#include "host_sim/engine/scheduler.hpp"
#include "host_sim/plant/presets.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace mitpar::fuzz {

struct Cage {
    Cage() : model(plant::preset("coke_can"), 1), scheduler(model) {}

    // Formats a peer's block as that board would at boot, for the image to attach to.
    template <std::size_t N>
    void format_as(hal::BoardId owner, const hal::messaging::ChannelSpec (&specs)[N]) {
        MITPAR_FUZZ_CHECK(
            hal::messaging::format_block(model.processor(owner).own_dpram, owner, specs, N).ok());
    }

    engine::CageModel model;
    engine::Scheduler scheduler;
};

// Types `typed` at `board`'s terminal line by line (at most `most_lines`), checking each
// answer ends with `prompt`.
inline void type_lines(Cage& cage, hal::BoardId board, std::string_view typed,
                       std::string_view prompt, std::size_t most_lines) {
    auto& duart = cage.model.console(board);
    std::size_t lines = 0;
    for (std::size_t at = 0; at < typed.size() && lines < most_lines; ++lines) {
        std::size_t end = typed.find_first_of("\r\n", at);
        const bool ended = end != std::string_view::npos;
        end = !ended ? typed.size() : end + 1;
        if (ended && typed[end - 1] == '\r' && end < typed.size() && typed[end] == '\n')
            ++end;  // "\r\n" ends one line
        const std::size_t before = duart.transmitted().size();
        duart.push_input(std::string(typed.substr(at, end - at)));
        at = end;
        const engine::SimTime was = cage.scheduler.now();
        const engine::RunResult result = cage.scheduler.run_for(3 * engine::kMillisecond);
        MITPAR_FUZZ_CHECK(result.reason == engine::StopReason::kTimeLimit);
        MITPAR_FUZZ_CHECK(cage.scheduler.now() > was);
        const std::string& out = duart.transmitted();
        if (ended && !prompt.empty()) {
            MITPAR_FUZZ_CHECK(out.size() > before);
            MITPAR_FUZZ_CHECK(out.size() >= prompt.size() &&
                              out.compare(out.size() - prompt.size(), prompt.size(), prompt.data(),
                                          prompt.size()) == 0);
        }
    }
}

}  // namespace mitpar::fuzz

#pragma once
// --engine native|emulated and --images DIR, for the subcommands that run the cell (`run`,
// `probe`): the host-compiled images on the lockstep scheduler, or the cross-built 68020
// images from DIR on the emulated cage (host_sim/cell/cell_engine.hpp).

#include <CLI/CLI.hpp>
#include <string>

#include "host_sim/cell/cell_engine.hpp"

namespace mitpar::sim {

struct EngineChoice {
    std::string engine = "native";
    std::string images = "build/m68k/firmware";  // where ./mitpar firmware puts them
};

void add_engine_options(CLI::App& command, EngineChoice& choice);

// Throws std::invalid_argument naming the option: an unknown engine, or an image the
// emulated engine needs that is not in the folder.
cell::EngineFactory engine_factory(const EngineChoice& choice);

}  // namespace mitpar::sim

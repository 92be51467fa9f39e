#include "host_sim/cli/engine_choice.hpp"

#include <filesystem>
#include <stdexcept>

#include "host_sim/cell/cell_series_runner.hpp"
#include "host_sim/cell/emulated_engine.hpp"
#include "host_sim/cell/native_engine.hpp"

namespace mitpar::sim {

void add_engine_options(CLI::App& command, EngineChoice& choice) {
    command
        .add_option("--engine", choice.engine,
                    "native: the host-compiled images; emulated: the 68020 images on three "
                    "emulated CPUs at 16 MHz")
        ->check(CLI::IsMember({"native", "emulated"}))
        ->capture_default_str();
    command
        .add_option("--images", choice.images,
                    "With --engine emulated: the folder of servo.srec, force_io.srec and "
                    "learner.srec")
        ->capture_default_str();
}

cell::EngineFactory engine_factory(const EngineChoice& choice) {
    if (choice.engine == "native") {
        return cell::native_engine(cell::series_scheduler());
    }
    if (choice.engine != "emulated") {
        throw std::invalid_argument("--engine " + choice.engine +
                                    ": not an engine (native or emulated)");
    }
    for (const hal::BoardId board : hal::kBoards) {
        const std::filesystem::path image = cell::image_file(choice.images, board);
        if (!std::filesystem::is_regular_file(image)) {
            throw std::invalid_argument("--images " + choice.images + ": no " +
                                        image.filename().string() +
                                        " there (./mitpar firmware builds the images into "
                                        "build/m68k/firmware)");
        }
    }
    return cell::emulated_engine(choice.images);
}

}  // namespace mitpar::sim

#include "host_sim/cli/plant_choice.hpp"

#include "host_sim/plant/config_loader.hpp"
#include "host_sim/plant/presets.hpp"

namespace mitpar::sim {

void PlantChoice::add_options(CLI::App& app) {
    app.add_option("--preset", preset, "Named plant")
        ->check(CLI::IsMember(plant::preset_names()))
        ->capture_default_str();
    app.add_option("--config", config_file, "TOML file overriding the preset")
        ->check(CLI::ExistingFile);
    app.add_option("--seed", seed, "Seed for every random draw")->capture_default_str();
}

plant::PlantConfig PlantChoice::load() const {
    if (config_file.empty()) {
        return plant::preset(preset);
    }
    return plant::load_config_file(config_file);
}

}  // namespace mitpar::sim

// mitpar-sim: the host simulation's command line. Subcommands live one per file.
#include <CLI/CLI.hpp>
#include <iostream>

#include "host_sim/cli/cage_command.hpp"
#include "host_sim/cli/cell_runner.hpp"
#include "host_sim/cli/merge_command.hpp"
#include "host_sim/cli/plant_choice.hpp"
#include "host_sim/cli/probe_command.hpp"
#include "host_sim/cli/run_command.hpp"
#include "host_sim/cli/sweep_command.hpp"
#include "host_sim/cli/table_command.hpp"
#include "host_sim/plant/config_loader.hpp"

int main(int argc, char** argv) {
    CLI::App app{"MITPAR host simulation"};
    app.require_subcommand(1);
    mitpar::sim::PlantChoice plant;
    plant.add_options(app);
    int status = 0;
    mitpar::sim::add_probe_command(app, plant, status);
    mitpar::sim::add_run_command(app, mitpar::sim::make_cell_runner, status);
    mitpar::sim::add_sweep_command(app, mitpar::sim::make_cell_runner, status);
    mitpar::sim::add_merge_command(app, status);
    mitpar::sim::add_table_command(app, status);
    mitpar::sim::add_cage_command(app, plant, status);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const mitpar::plant::ConfigError& e) {
        std::cerr << "mitpar-sim: " << e.what() << "\n";
        return 2;
    }
    return status;
}

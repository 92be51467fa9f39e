#pragma once
// `mitpar-sim cage`: the virtual cage to download into. The three boards on the emulated
// engine, each in its ROM monitor with its console on a pseudo-terminal (one line per
// board on stdout: `servo /dev/pts/N`); mitpar-load and terminal programs open those as
// the boards' serial ports. Runs until --seconds of simulated time have passed, or until
// SIGINT or SIGTERM (exit 0 either way); --speed paces simulated time against the wall
// clock here, never inside the cage. The plant is the basic experiment's. The host acts
// as in `mitpar-sim run` (host_sim/cell/cell_host.hpp): it reads the learner's assembly
// log off the memory board, presents a new part on each assembly's start, and prints a
// line on stderr for every finished assembly.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

namespace mitpar::sim {

struct PlantChoice;  // plant_choice.hpp

struct CageOptions {
    std::string speed = "1";  // simulated seconds per wall second, or "max": no waiting
    std::optional<double> seconds;
};

// `exit_code` is set when the subcommand runs.
void add_cage_command(CLI::App& app, PlantChoice& plant, int& exit_code);

// The work, separate from parsing. 2: a bad --speed or --seconds; 1: no pseudo-terminals.
int execute_cage(const CageOptions& options, std::uint64_t seed, std::ostream& out,
                 std::ostream& err);

}  // namespace mitpar::sim

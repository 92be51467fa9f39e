#include "host_sim/cli/cage_command.hpp"

#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "firmware/learner/names.hpp"
#include "host_sim/cell/cell_host.hpp"
#include "host_sim/cli/plant_choice.hpp"
#include "host_sim/emulated/pty_cage.hpp"
#include "host_sim/series/experiments.hpp"
#include "host_sim/series/run_config.hpp"

namespace mitpar::sim {
namespace {

volatile std::sig_atomic_t stop_signal = 0;

void on_stop_signal(int signal) {
    stop_signal = signal;
}

// Simulated seconds per wall second; nullopt for "max". Throws std::invalid_argument.
std::optional<double> parse_speed(const std::string& text) {
    if (text == "max") {
        return std::nullopt;
    }
    std::size_t used = 0;
    double speed = 0;
    try {
        speed = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size() || !(speed > 0)) {
        throw std::invalid_argument("--speed '" + text +
                                    "': expected a positive number (simulated seconds per wall "
                                    "second) or 'max'");
    }
    return speed;
}

double seconds_of(engine::SimTime time) {
    return static_cast<double>(time) / engine::kSecond;
}

// What the host's log reader hears, one line per finished assembly, as `run` logs it.
class AssemblyLines final : public cell::AssemblyLogListener {
  public:
    AssemblyLines(std::ostream& out, const emulated::EmulatedCage& cage) : out_(out), cage_(cage) {}

    void on_assembly(const protocol::AssemblyRecord& record) override {
        if (record.outcome == protocol::AssemblyOutcome::kStarted) {
            return;
        }
        namespace fl = firmware::learner;
        out_ << "mitpar-sim cage: assembly " << record.number << " "
             << fl::to_string(record.outcome)
             << (record.reason == protocol::AssemblyReason::kNone
                     ? std::string()
                     : std::string(" (") + fl::to_string(record.reason) + ")")
             << ", " << record.total_x_moves << " moves, at " << seconds_of(cage_.now())
             << " s simulated\n";
        out_.flush();
    }
    void on_branch_point(const protocol::BranchPointRecord&) override {}

  private:
    std::ostream& out_;
    const emulated::EmulatedCage& cage_;
};

}  // namespace

int execute_cage(const CageOptions& options, std::uint64_t seed, std::ostream& out,
                 std::ostream& err) {
    std::optional<double> speed;
    try {
        speed = parse_speed(options.speed);
        if (options.seconds && !(*options.seconds > 0)) {
            throw std::invalid_argument("--seconds " + std::to_string(*options.seconds) +
                                        ": expected a positive number of simulated seconds");
        }
    } catch (const std::invalid_argument& e) {
        err << "mitpar-sim cage: " << e.what() << "\n";
        return 2;
    }
    std::optional<emulated::PtyCage> cell;
    try {
        cell.emplace(series::run_config_for(series::find_experiment("basic")).plant, seed);
    } catch (const std::exception& e) {
        err << "mitpar-sim cage: " << e.what() << "\n";
        return 1;
    }
    // Before the ptys are printed: whoever reads them may stop the cage at once.
    stop_signal = 0;
    std::signal(SIGINT, on_stop_signal);
    std::signal(SIGTERM, on_stop_signal);
    using hal::kBoards;
    for (const hal::BoardId board : kBoards) {
        out << hal::to_string(board) << " " << cell->slave_path(board) << "\n";
    }
    out.flush();

    const std::optional<engine::SimTime> end =
        options.seconds ? std::optional<engine::SimTime>(static_cast<engine::SimTime>(
                              *options.seconds * static_cast<double>(engine::kSecond)))
                        : std::nullopt;
    std::array<emulated::CpuState, hal::kBoardCount> states{};
    for (const hal::BoardId board : kBoards) {
        states[hal::index_of(board)] = cell->cage().cpu(board).state();
    }
    const auto wall_start = std::chrono::steady_clock::now();
    emulated::EmulatedCage& cage = cell->cage();
    // The host's side as in `run`: the assembly log off the memory board, a new part on
    // every assembly's start.
    cell::CellHost host(emulated::host_view(cage.memory().memory_board()), cage.cage().plant(),
                        seed);
    AssemblyLines lines(err, cage);
    host.set_log_listener(&lines);
    while (stop_signal == 0 && (!end || cage.now() < *end)) {
        cell->pump();
        host.serve();
        for (const hal::BoardId board : kBoards) {
            const emulated::EmulatedCpu& cpu = cage.cpu(board);
            emulated::CpuState& seen = states[hal::index_of(board)];
            if (cpu.state() != seen) {
                seen = cpu.state();
                err << "mitpar-sim cage: " << hal::to_string(board) << " CPU "
                    << emulated::to_string(seen) << (cpu.fault().empty() ? "" : ": ") << cpu.fault()
                    << " at " << seconds_of(cage.now()) << " s simulated\n";
            }
        }
        if (speed && cage.now() % engine::kMillisecond == 0) {
            std::this_thread::sleep_until(
                wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(seconds_of(cage.now()) / *speed)));
        }
    }
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    if (stop_signal != 0) {
        err << "mitpar-sim cage: stopped by " << (stop_signal == SIGINT ? "SIGINT" : "SIGTERM")
            << " after ";
    } else {
        err << "mitpar-sim cage: ran ";
    }
    err << seconds_of(cage.now()) << " s simulated in " << wall << " s wall\n";
    return 0;
}

void add_cage_command(CLI::App& app, PlantChoice& plant, int& exit_code) {
    auto* cmd = app.add_subcommand(
        "cage",
        "The virtual cage: the three boards emulated, each in its ROM monitor with its console "
        "on a pseudo-terminal (prints one line per board: NAME /dev/pts/N)");
    auto o = std::make_shared<CageOptions>();
    cmd->add_option("--speed", o->speed,
                    "Simulated seconds per wall second, or 'max' to run as fast as it can")
        ->capture_default_str();
    cmd->add_option("--seconds", o->seconds,
                    "Stop after this much simulated time (default: run until SIGINT/SIGTERM)");
    cmd->callback([o, &plant, &exit_code] {
        exit_code = execute_cage(*o, plant.seed, std::cout, std::cerr);
    });
}

}  // namespace mitpar::sim

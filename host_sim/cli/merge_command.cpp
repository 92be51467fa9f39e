#include "host_sim/cli/merge_command.hpp"

#include <functional>
#include <iostream>

#include "host_sim/series/output_file.hpp"
#include "host_sim/sweep/sweep_contents.hpp"
#include "host_sim/sweep/sweep_csv.hpp"
#include "host_sim/sweep/sweep_plots.hpp"
#include "host_sim/sweep/sweep_table.hpp"

namespace mitpar::sim {
namespace {

namespace fs = std::filesystem;

bool write_file(const fs::path& path, const std::function<void(std::ostream&)>& body,
                std::ostream& out, std::ostream& err) {
    try {
        series::write_output_file(path, body);
    } catch (const std::runtime_error& e) {
        err << "mitpar-sim merge: " << e.what() << "\n";
        return false;
    }
    out << "wrote " << path.string() << "\n";
    return true;
}

}  // namespace

int execute_merge(const std::string& dir, bool plots, std::ostream& out, std::ostream& err) {
    sweep::SweepContents contents;
    try {
        contents = sweep::read_sweep(dir);
    } catch (const std::exception& e) {
        err << "mitpar-sim merge: " << e.what() << "\n";
        return 2;
    }
    if (contents.series.empty()) {
        err << "mitpar-sim merge: " << dir << ": no finished series (no folder with "
            << "complete.json); run `mitpar-sim sweep --out " << dir << "` first\n";
        return 2;
    }
    const fs::path d(dir);
    const bool written =
        write_file(
            d / "sweep.csv", [&](std::ostream& o) { sweep::write_sweep_csv(contents, o); }, out,
            err) &&
        write_file(
            d / "sweep_timing.csv",
            [&](std::ostream& o) { sweep::write_sweep_timing_csv(contents, o); }, out, err) &&
        write_file(
            d / "sweep.md", [&](std::ostream& o) { sweep::write_sweep_table(contents, o); }, out,
            err);
    if (!written) {
        return 2;
    }
    int status = 0;
    if (plots) {
        try {
            for (const fs::path& p : sweep::write_sweep_plots(contents, d)) {
                out << "wrote " << p.string() << "\n";
            }
        } catch (const std::exception& e) {  // PlotError, SweepError
            err << "mitpar-sim merge: plots: " << e.what() << "\n";
            status = 1;
        }
    }
    if (!contents.unfinished.empty()) {
        err << "mitpar-sim merge: " << contents.unfinished.size()
            << " folder(s) hold no finished series, left out:";
        for (const std::string& f : contents.unfinished) {
            err << " " << f;
        }
        err << "\n";
        status = 1;
    }
    out << "merged " << contents.series.size() << " series\n";
    return status;
}

void add_merge_command(CLI::App& app, int& exit_code) {
    auto* cmd = app.add_subcommand(
        "merge", "Merge a sweep's series into DIR: sweep.csv, sweep.md and PI1 plots");
    auto dir = std::make_shared<std::string>();
    auto plots = std::make_shared<bool>(true);
    cmd->add_option("DIR", *dir, "The sweep's --out folder")
        ->required()
        ->check(CLI::ExistingDirectory);
    cmd->add_flag("!--no-plots", *plots, "Skip the gnuplot PNGs");
    cmd->callback([dir, plots, &exit_code] {
        exit_code = execute_merge(*dir, *plots, std::cout, std::cerr);
    });
}

}  // namespace mitpar::sim

#pragma once
// A series's output folder (series_outputs.hpp names the files) written while the series
// runs: each assemblies.csv line once its row is final, each branch point and console
// line as it comes, so a series of any length holds no more than the rows still waiting
// for their PI window (SeriesLog with a sink). finish() writes the files of the end.

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <string_view>

#include "host_sim/series/learning_axes.hpp"
#include "host_sim/series/series_log.hpp"
#include "host_sim/series/series_runner.hpp"
#include "host_sim/series/series_summary.hpp"
#include "host_sim/series/summary_json.hpp"

namespace mitpar::series {

class SeriesFiles final : public SeriesObserver, private SeriesRowSink {
  public:
    // Creates `dir` and opens assemblies.csv, branch_points.csv and, with `plot_data`,
    // learning_curve.dat (plots.hpp). `baseline`: the leading no-learning assemblies
    // (learning_axes.hpp). Throws std::runtime_error naming what it could not.
    SeriesFiles(std::filesystem::path dir, bool plot_data, std::uint32_t baseline = 0);
    SeriesFiles(const SeriesFiles&) = delete;
    SeriesFiles& operator=(const SeriesFiles&) = delete;

    void on_assembly(const protocol::AssemblyRecord& record, std::uint64_t sim_time_us) override;
    void on_branch_point(const protocol::BranchPointRecord& record) override;
    void on_console(const std::string& board, std::string_view text) override;
    void on_operator(const std::string& line) override;

    // The rows still waiting, the rest of each console, table.txt, summary.json and
    // timing.json; every file closed and checked. Throws std::runtime_error naming a file
    // that could not be written.
    SeriesSummary finish(const SeriesOutcome& outcome, const SummaryContext& context,
                         double wall_seconds);
    // Removes every file it wrote (a series that never ran leaves none).
    void discard();

    const SeriesLog& log() const { return log_; }
    // learning_curve.dat's data lines so far.
    std::size_t plot_points() const { return plot_points_; }
    // State visits before the first learning assembly (render_plots).
    std::uint64_t visits_at_baseline() const { return visits_at_baseline_; }

  private:
    void on_row(const AssemblyRow& row) override;
    void on_branch_point(const protocol::BranchPointRecord& point,
                         std::optional<protocol::AssemblyOutcome> outcome) override;
    std::ofstream& open(const std::filesystem::path& name);
    std::ofstream& console(const std::string& board);

    std::filesystem::path dir_;
    SeriesLog log_;
    std::map<std::filesystem::path, std::ofstream> files_;  // by name under dir_
    std::ofstream* assemblies_;
    std::ofstream* branch_points_;
    std::ofstream* plot_data_ = nullptr;
    std::ofstream* operator_log_ = nullptr;
    std::size_t plot_points_ = 0;
    std::uint32_t baseline_;
    LearningAxesBuilder learning_;
    std::uint64_t visits_ = 0;  // state visits of the rows handed on
    std::uint64_t visits_at_baseline_ = 0;
};

}  // namespace mitpar::series

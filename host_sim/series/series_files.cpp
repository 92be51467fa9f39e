#include "host_sim/series/series_files.hpp"

#include <stdexcept>
#include <utility>

#include "host_sim/series/csv_writers.hpp"
#include "host_sim/series/plots.hpp"
#include "host_sim/series/series_outputs.hpp"

namespace mitpar::series {

namespace fs = std::filesystem;

SeriesFiles::SeriesFiles(fs::path dir, bool plot_data, std::uint32_t baseline)
    : dir_(std::move(dir)),
      log_(static_cast<SeriesRowSink&>(*this)),
      assemblies_((create_output_dir(dir_), &open("assemblies.csv"))),
      branch_points_(&open("branch_points.csv")),
      baseline_(baseline),
      learning_(baseline) {
    write_assemblies_header(*assemblies_);
    write_branch_points_header(*branch_points_);
    if (plot_data) {
        plot_data_ = &open("learning_curve.dat");
        write_plot_data_header(*plot_data_);
    }
}

std::ofstream& SeriesFiles::open(const fs::path& name) {
    std::ofstream& file = files_[name];
    file.open(dir_ / name, std::ios::binary | std::ios::trunc);
    if (!file) {
        throw std::runtime_error((dir_ / name).string() + ": cannot write");
    }
    return file;
}

std::ofstream& SeriesFiles::console(const std::string& board) {
    const fs::path name = fs::path("consoles") / (board + ".log");
    const auto found = files_.find(name);
    if (found != files_.end()) {
        return found->second;
    }
    create_output_dir(dir_ / "consoles");
    return open(name);
}

void SeriesFiles::on_assembly(const protocol::AssemblyRecord& record, std::uint64_t sim_time_us) {
    log_.on_assembly(record, sim_time_us);
}

void SeriesFiles::on_branch_point(const protocol::BranchPointRecord& record) {
    log_.on_branch_point(record);
}

void SeriesFiles::on_row(const AssemblyRow& row) {
    write_assembly_line(row, *assemblies_);
    learning_.add_row(row);
    if (row.record.number == baseline_ + 1) {
        visits_at_baseline_ = visits_;
    }
    if (plot_data_ != nullptr) {
        plot_points_ += write_plot_data_line(row, visits_, *plot_data_) ? 1 : 0;
    }
    visits_ += row.record.states_visited;
}

void SeriesFiles::on_branch_point(const protocol::BranchPointRecord& point,
                                  std::optional<protocol::AssemblyOutcome> outcome) {
    write_branch_point_line(point, outcome, *branch_points_);
    learning_.add_branch_point(point);
}

void SeriesFiles::on_console(const std::string& board, std::string_view text) {
    console(board).write(text.data(), static_cast<std::streamsize>(text.size()));
}

void SeriesFiles::on_operator(const std::string& line) {
    if (operator_log_ == nullptr) {
        operator_log_ = &open("operator.log");
    }
    *operator_log_ << line << '\n';
}

SeriesSummary SeriesFiles::finish(const SeriesOutcome& outcome, const SummaryContext& context,
                                  double wall_seconds) {
    log_.finish();
    for (const SeriesOutcome::Console& rest : outcome.consoles) {
        on_console(rest.board, rest.text);
    }
    for (auto& [name, file] : files_) {
        file.close();
        if (!file) {
            throw std::runtime_error((dir_ / name).string() + ": cannot write");
        }
    }
    SeriesSummary summary = log_.summary(outcome.sim_time_us, wall_seconds);
    summary.learning = learning_.finish();
    write_closing_files(dir_, summary, outcome, context);
    return summary;
}

void SeriesFiles::discard() {
    std::error_code ec;
    for (auto& [name, file] : files_) {
        file.close();
        fs::remove(dir_ / name, ec);
    }
    files_.clear();
    fs::remove(dir_ / "consoles", ec);  // only if empty
    fs::remove(dir_, ec);               // only if empty
}

}  // namespace mitpar::series

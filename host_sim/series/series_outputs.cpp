#include "host_sim/series/series_outputs.hpp"

#include <ostream>
#include <stdexcept>

#include "host_sim/series/csv_writers.hpp"
#include "host_sim/series/output_file.hpp"
#include "host_sim/series/table_files.hpp"

namespace mitpar::series {

namespace fs = std::filesystem;

void create_output_dir(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) {
        throw std::runtime_error(dir.string() + ": cannot create (" + ec.message() + ")");
    }
}

void write_closing_files(const fs::path& dir, const SeriesSummary& summary,
                         const SeriesOutcome& outcome, const SummaryContext& context) {
    write_output_file(dir / "table.txt", [&](std::ostream& o) { o << table_text(outcome.table); });
    write_output_file(dir / "summary.json",
                      [&](std::ostream& o) { write_summary_json(summary, context, o); });
    if (!outcome.timing_json.empty()) {
        write_output_file(dir / "timing.json", [&](std::ostream& o) { o << outcome.timing_json; });
    }
}

SeriesSummary write_series_outputs(const fs::path& dir, const SeriesLog& log,
                                   const SeriesOutcome& outcome, const SummaryContext& context,
                                   double wall_seconds) {
    create_output_dir(dir);
    write_output_file(dir / "assemblies.csv",
                      [&](std::ostream& o) { write_assemblies_csv(log, o); });
    write_output_file(dir / "branch_points.csv",
                      [&](std::ostream& o) { write_branch_points_csv(log, o); });
    SeriesSummary summary = summarize(log, outcome.sim_time_us, wall_seconds);
    summary.learning = learning_axes(log.rows(), log.branch_points(), context.baseline_assemblies);
    write_closing_files(dir, summary, outcome, context);
    if (!outcome.consoles.empty()) {
        create_output_dir(dir / "consoles");
    }
    for (const SeriesOutcome::Console& console : outcome.consoles) {
        write_output_file(dir / "consoles" / (console.board + ".log"), [&](std::ostream& o) {
            o << log.console(console.board) << console.text;
        });
    }
    return summary;
}

}  // namespace mitpar::series

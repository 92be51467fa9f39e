#pragma once
// Everything a series reports to the host, in order, with the per-assembly PI1/PI2
// windows of eqs 4.1/4.2 (learner/metrics: 20 counted assemblies, zero-move ones left out).
//
// A window looks ahead, so a row is final once 20 counted assemblies from it have
// finished (a zero-move row at once, but rows stay in order). A log either keeps every
// row and branch point (rows(), branch_points()) or hands each on to a SeriesRowSink as it
// becomes final and keeps only the rows still waiting (held_rows(): the rows since the
// 20th counted assembly from the end), so what it holds does not grow with the series.

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "firmware/protocol/messages.hpp"
#include "host_sim/series/assembly_row.hpp"
#include "host_sim/series/series_runner.hpp"
#include "host_sim/series/series_summary.hpp"
#include "learner/metrics.hpp"

namespace mitpar::series {

class SeriesRowSink {
  public:
    virtual ~SeriesRowSink() = default;
    // The rows in order, each once its window is known.
    virtual void on_row(const AssemblyRow& row) = 0;
    // Each branch point as it comes, with its assembly's outcome if that has finished.
    virtual void on_branch_point(const protocol::BranchPointRecord& point,
                                 std::optional<protocol::AssemblyOutcome> outcome) = 0;
};

class SeriesLog : public SeriesObserver {
  public:
    SeriesLog() = default;                                     // keeps everything
    explicit SeriesLog(SeriesRowSink& sink) : sink_(&sink) {}  // hands it on

    void on_assembly(const protocol::AssemblyRecord& record, std::uint64_t sim_time_us) override;
    void on_branch_point(const protocol::BranchPointRecord& record) override;
    // Kept by a log that keeps everything; a log with a sink leaves the consoles to its
    // owner (SeriesFiles writes them as they come).
    void on_console(const std::string& board, std::string_view text) override;

    // Hands the rows still waiting to the sink, without windows (none can come now).
    void finish();

    // The rows kept and those waiting, in order (a log with a sink: only those waiting).
    std::vector<AssemblyRow> rows() const;
    // The branch points kept (none with a sink).
    const std::vector<protocol::BranchPointRecord>& branch_points() const { return branch_points_; }
    // What `board` printed that the runner handed on (a log without a sink; else empty).
    std::string_view console(const std::string& board) const;
    // Rows waiting for their window.
    std::size_t held_rows() const { return waiting_.size(); }
    std::size_t finished() const { return finished_; }
    std::uint32_t inserted() const { return inserted_; }
    // Simulated time from the first record received to the last.
    std::uint64_t sim_span_us() const { return last_time_us_ - first_time_us_; }
    // The outcome of assembly `number`, if it has finished (with a sink: if it is the last
    // finished or still waiting).
    std::optional<protocol::AssemblyOutcome> outcome_of(std::uint32_t number) const;
    // summary.json's numbers over every row so far (those waiting without windows).
    SeriesSummary summary(std::uint64_t sim_time_us, double wall_seconds) const;

  private:
    // Hands on every waiting row that is final.
    void release();
    void hand_on(const AssemblyRow& row);

    SeriesRowSink* sink_ = nullptr;
    std::vector<AssemblyRow> kept_;
    std::vector<protocol::BranchPointRecord> branch_points_;
    std::map<std::string, std::string> consoles_;            // by board
    std::deque<AssemblyRow> waiting_;                        // without windows yet
    std::vector<learner::AssemblyMetrics> waiting_metrics_;  // one per waiting row
    std::size_t waiting_counted_ = 0;                        // waiting rows not zero-move
    SummaryBuilder summary_;                                 // of the rows handed on
    std::optional<std::uint64_t> started_at_us_;
    std::uint32_t started_number_ = 0;
    std::size_t finished_ = 0;
    std::uint32_t inserted_ = 0;
    std::uint32_t last_number_ = 0;
    protocol::AssemblyOutcome last_outcome_ = protocol::AssemblyOutcome::kStarted;
    bool any_ = false;
    std::uint64_t first_time_us_ = 0;
    std::uint64_t last_time_us_ = 0;
};

learner::AssemblyMetrics metrics_of(const protocol::AssemblyRecord& record);

}  // namespace mitpar::series

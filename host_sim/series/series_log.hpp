#pragma once
// Everything a series reports to the host, in order, with the per-assembly PI1/PI2
// windows of eqs 4.1/4.2 (learner/metrics: 20 counted assemblies, zero-move ones left out).

#include <cstdint>
#include <optional>
#include <vector>

#include "firmware/protocol/messages.hpp"
#include "host_sim/series/series_runner.hpp"
#include "learner/metrics.hpp"

namespace mitpar::series {

struct AssemblyRow {
    protocol::AssemblyRecord record;    // a finishing record (never kStarted)
    std::uint64_t sim_duration_us = 0;  // the record's, or measured from its kStarted
    std::optional<double> pi1;          // of the window starting here; empty if zero-move, fewer
    std::optional<double> pi2;          // than 20 counted assemblies remain, or a 0 denominator
};

class SeriesLog : public SeriesObserver {
  public:
    void on_assembly(const protocol::AssemblyRecord& record, std::uint64_t sim_time_us) override;
    void on_branch_point(const protocol::BranchPointRecord& record) override;

    // Rows with their windows (computed on demand: windows look ahead).
    std::vector<AssemblyRow> rows() const;
    const std::vector<protocol::BranchPointRecord>& branch_points() const { return branch_points_; }
    std::size_t finished() const { return records_.size(); }
    std::uint32_t inserted() const { return inserted_; }
    // Simulated time from the first record received to the last.
    std::uint64_t sim_span_us() const { return last_time_us_ - first_time_us_; }
    // The outcome of assembly `number`, if it has finished.
    std::optional<protocol::AssemblyOutcome> outcome_of(std::uint32_t number) const;

  private:
    std::vector<protocol::AssemblyRecord> records_;
    std::vector<std::uint64_t> durations_us_;
    std::vector<protocol::BranchPointRecord> branch_points_;
    std::optional<std::uint64_t> started_at_us_;
    std::uint32_t started_number_ = 0;
    std::uint32_t inserted_ = 0;
    bool any_ = false;
    std::uint64_t first_time_us_ = 0;
    std::uint64_t last_time_us_ = 0;
};

learner::AssemblyMetrics metrics_of(const protocol::AssemblyRecord& record);

}  // namespace mitpar::series

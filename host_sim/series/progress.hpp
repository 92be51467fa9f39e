#pragma once
// The progress line on stderr while a series runs:
//   assembly 37/150  inserted 35  PI1 0.93  sim 612.4 s
// rewritten in place (\r) on a terminal, one line per 10 assemblies (and the last)
// otherwise. PI1 is that of the last 20 counted assemblies ("--" until there are 20).
// It forwards every message to the observer it wraps, and prints the operator's lines
// (`operator: ...`) on lines of their own.

#include <cstdint>
#include <deque>
#include <iosfwd>
#include <string>
#include <string_view>

#include "host_sim/series/series_runner.hpp"
#include "learner/metrics.hpp"

namespace mitpar::series {

class ProgressObserver : public SeriesObserver {
  public:
    ProgressObserver(SeriesObserver& inner, std::uint32_t total, std::ostream& out, bool in_place);
    void on_assembly(const protocol::AssemblyRecord& record, std::uint64_t sim_time_us) override;
    void on_branch_point(const protocol::BranchPointRecord& record) override;
    void on_console(const std::string& board, std::string_view text) override;
    void on_operator(const std::string& line) override;
    // Ends an in-place line.
    void finish();

  private:
    SeriesObserver& inner_;
    std::uint32_t total_;
    std::ostream& out_;
    bool in_place_;
    bool pending_newline_ = false;
    std::uint32_t finished_ = 0;
    std::uint32_t inserted_ = 0;
    // The last kPerformanceWindow counted assemblies' metrics, and the zero-move ones
    // among them.
    std::deque<learner::AssemblyMetrics> recent_;
    std::size_t recent_counted_ = 0;
};

}  // namespace mitpar::series

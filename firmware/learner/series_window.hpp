// The last kPerformanceWindow counted assemblies (zero-move ones left out, §4.2), for the
// PI1/PI2 the `status` command shows.
#pragma once

#include <array>
#include <cstddef>

#include "learner/metrics.hpp"

namespace mitpar::firmware::learner {

class SeriesWindow {
  public:
    void add(const mitpar::learner::AssemblyMetrics& metrics);
    std::size_t counted() const { return count_; }
    // PI1/PI2 over the counted assemblies held (up to a full window); false if none.
    bool window(mitpar::learner::PerformanceWindow* out) const;

  private:
    std::array<mitpar::learner::AssemblyMetrics, mitpar::learner::kPerformanceWindow> held_{};
    std::size_t count_ = 0;
};

}  // namespace mitpar::firmware::learner

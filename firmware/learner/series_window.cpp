#include "firmware/learner/series_window.hpp"

#include <span>

namespace mitpar::firmware::learner {

namespace lrn = mitpar::learner;

void SeriesWindow::add(const lrn::AssemblyMetrics& metrics) {
    if (lrn::is_zero_move(metrics)) {
        return;
    }
    if (count_ == held_.size()) {
        for (std::size_t i = 1; i < held_.size(); ++i) {
            held_[i - 1] = held_[i];
        }
        --count_;
    }
    held_[count_++] = metrics;
}

bool SeriesWindow::window(lrn::PerformanceWindow* out) const {
    if (count_ == 0) {
        return false;
    }
    return lrn::performance_window(std::span(held_.data(), count_), 0, out, count_);
}

}  // namespace mitpar::firmware::learner

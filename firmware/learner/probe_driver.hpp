// One approach of the §4.1 state-resolution probe as a pure step function: the approach
// phase of learner::MoveDriver without the search. The first settled measurement (the
// start pose) is the origin; each measurement under the force limit (eq. 2.1, the
// configuration's force_limit and torque_arm) asks for the next NAP increment of
// increment_z from the origin's X, Z and Θ, as the driver does; the first one at or over
// the limit is the probe's result, its ΔF/ΔZ taken over the last increment with the
// measured ΔZ (the driver's branch-point state). `travel` inches of NAP without meeting
// the limit give up.
#pragma once

#include <cstdint>

#include "firmware/protocol/messages.hpp"
#include "learner/config.hpp"
#include "learner/move_driver.hpp"

namespace mitpar::firmware::learner {

struct ProbeStep {
    // kStep: move to `next` and measure again; otherwise the approach is over.
    protocol::ProbeOutcome outcome = protocol::ProbeOutcome::kStep;
    protocol::AssemblyReason reason = protocol::AssemblyReason::kNone;
    mitpar::learner::GripCommand next{};
};

class ProbeDriver {
  public:
    ProbeDriver() = default;
    ProbeDriver(const mitpar::learner::LearnerConfig& config, double travel)
        : config_(config), travel_(travel) {}

    ProbeStep step(const mitpar::learner::Measurement& m);
    // The values of the last measurement: number and outcome are the caller's.
    const protocol::ProbeRecord& values() const { return values_; }

  private:
    mitpar::learner::LearnerConfig config_{};
    double travel_ = 0.0;
    bool started_ = false;
    mitpar::learner::GripCommand origin_{};
    std::uint32_t steps_ = 0;  // NAP increments commanded
    mitpar::learner::Measurement previous_{};
    protocol::ProbeRecord values_{};
};

}  // namespace mitpar::firmware::learner

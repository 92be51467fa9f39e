// Names the console and the logs print for the service's states and the wire's results.
#pragma once

#include <cstdint>

#include "firmware/protocol/messages.hpp"
#include "learner/move_driver.hpp"

namespace mitpar::firmware::learner {

// kWithdrawing: between two assemblies, the peg going up to retract_z; the next assembly
// (and its offset reset, which needs the peg free of the hole) begins once it settled.
// kAwaitingServo: a force overload tripped the servo; the withdraw waits for its `reset`.
// kFinishing: the ended assembly's table save or records still going out (a piece a
// background pass, LearnerService::work()); the next assembly begins, or the series ends,
// once they are out.
enum class SeriesState : std::uint8_t {
    kIdle,
    kResetting,
    kMoving,
    kWithdrawing,
    kAwaitingServo,
    kFinishing
};

// What the learner runs: a series of assemblies (`start N`) or the §4.1 probe (`probe N`),
// which shares a series' start, withdraw and abort handling.
enum class RunKind : std::uint8_t { kSeries, kProbe };

const char* to_string(SeriesState state);
const char* to_string(protocol::AssemblyOutcome outcome);
const char* to_string(protocol::AssemblyReason reason);
const char* to_string(protocol::ProbeOutcome outcome);
const char* to_string(mitpar::learner::SearchBranch branch);

}  // namespace mitpar::firmware::learner

#include "firmware/learner/names.hpp"

namespace mitpar::firmware::learner {

namespace msg = hal::messaging;
using mitpar::learner::SearchBranch;

const char* to_string(SeriesState state) {
    switch (state) {
        case SeriesState::kIdle:
            return "idle";
        case SeriesState::kResetting:
            return "resetting offsets";
        case SeriesState::kMoving:
            return "moving";
        case SeriesState::kWithdrawing:
            return "withdrawing";
        case SeriesState::kAwaitingServo:
            return "awaiting the servo (tripped: `reset` it)";
    }
    return "unknown";
}

const char* to_string(msg::AssemblyOutcome outcome) {
    switch (outcome) {
        case msg::AssemblyOutcome::kInserted:
            return "inserted";
        case msg::AssemblyOutcome::kFailed:
            return "failed";
        case msg::AssemblyOutcome::kAborted:
            return "aborted";
        case msg::AssemblyOutcome::kStarted:
            return "started";
    }
    return "unknown";
}

const char* to_string(msg::AssemblyReason reason) {
    switch (reason) {
        case msg::AssemblyReason::kNone:
            return "none";
        case msg::AssemblyReason::kMoveLimit:
            return "move limit";
        case msg::AssemblyReason::kForceOverload:
            return "force overload";
        case msg::AssemblyReason::kNoMoveLeft:
            return "search exhausted";
        case msg::AssemblyReason::kOperator:
            return "operator";
        case msg::AssemblyReason::kLinkLost:
            return "link lost";
        case msg::AssemblyReason::kSensorFault:
            return "sensor fault";
        case msg::AssemblyReason::kServoFault:
            return "servo fault";
        case msg::AssemblyReason::kInvalidMeasurement:
            return "invalid measurement";
        case msg::AssemblyReason::kInvalidConfig:
            return "invalid configuration";
        case msg::AssemblyReason::kOffsetResetFailed:
            return "offset reset failed";
        case msg::AssemblyReason::kNoAnswer:
            return "no answer";
        case msg::AssemblyReason::kMoveRejected:
            return "move rejected";
    }
    return "unknown";
}

const char* to_string(msg::ProbeOutcome outcome) {
    switch (outcome) {
        case msg::ProbeOutcome::kStarted:
            return "started";
        case msg::ProbeOutcome::kStep:
            return "step";
        case msg::ProbeOutcome::kReachedLimit:
            return "reached the limit";
        case msg::ProbeOutcome::kGaveUp:
            return "gave up";
        case msg::ProbeOutcome::kAborted:
            return "aborted";
    }
    return "unknown";
}

const char* to_string(SearchBranch branch) {
    switch (branch) {
        case SearchBranch::kNone:
            return "nap";
        case SearchBranch::kBold:
            return "bold";
        case SearchBranch::kX1:
            return "x1";
        case SearchBranch::kX1ThetaA:
            return "x1-theta-a";
        case SearchBranch::kX1ThetaB:
            return "x1-theta-b";
        case SearchBranch::kX2:
            return "x2";
        case SearchBranch::kX2ThetaA:
            return "x2-theta-a";
        case SearchBranch::kX2ThetaB:
            return "x2-theta-b";
    }
    return "unknown";
}

}  // namespace mitpar::firmware::learner

#include "firmware/learner/names.hpp"

namespace mitpar::firmware::learner {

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
        case SeriesState::kFinishing:
            return "finishing the last assembly (table save, records)";
    }
    return "unknown";
}

const char* to_string(protocol::AssemblyOutcome outcome) {
    switch (outcome) {
        case protocol::AssemblyOutcome::kInserted:
            return "inserted";
        case protocol::AssemblyOutcome::kFailed:
            return "failed";
        case protocol::AssemblyOutcome::kAborted:
            return "aborted";
        case protocol::AssemblyOutcome::kStarted:
            return "started";
    }
    return "unknown";
}

const char* to_string(protocol::AssemblyReason reason) {
    switch (reason) {
        case protocol::AssemblyReason::kNone:
            return "none";
        case protocol::AssemblyReason::kMoveLimit:
            return "move limit";
        case protocol::AssemblyReason::kForceOverload:
            return "force overload";
        case protocol::AssemblyReason::kNoMoveLeft:
            return "search exhausted";
        case protocol::AssemblyReason::kOperator:
            return "operator";
        case protocol::AssemblyReason::kLinkLost:
            return "link lost";
        case protocol::AssemblyReason::kSensorFault:
            return "sensor fault";
        case protocol::AssemblyReason::kServoFault:
            return "servo fault";
        case protocol::AssemblyReason::kInvalidMeasurement:
            return "invalid measurement";
        case protocol::AssemblyReason::kInvalidConfig:
            return "invalid configuration";
        case protocol::AssemblyReason::kOffsetResetFailed:
            return "offset reset failed";
        case protocol::AssemblyReason::kNoAnswer:
            return "no answer";
        case protocol::AssemblyReason::kMoveRejected:
            return "move rejected";
    }
    return "unknown";
}

const char* to_string(protocol::ProbeOutcome outcome) {
    switch (outcome) {
        case protocol::ProbeOutcome::kStarted:
            return "started";
        case protocol::ProbeOutcome::kStep:
            return "step";
        case protocol::ProbeOutcome::kReachedLimit:
            return "reached the limit";
        case protocol::ProbeOutcome::kGaveUp:
            return "gave up";
        case protocol::ProbeOutcome::kAborted:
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

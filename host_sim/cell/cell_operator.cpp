#include "host_sim/cell/cell_operator.hpp"

#include <algorithm>
#include <cstdio>

#include "firmware/learner/names.hpp"

namespace mitpar::cell {

namespace fl = firmware::learner;
using hal::BoardId;

namespace {

// How often the operator looks at the cage while something runs.
constexpr engine::SimTime kOperatorRound = 2 * engine::kSecond;
// How long the operator waits for the robot to stand after freeing a peg.
constexpr engine::SimTime kStandLimit = 30 * engine::kSecond;

std::string value_text(const fl::ConfigKey& key, double value) {
    char text[40];
    if (key.kind == fl::KeyKind::kReal) {
        std::snprintf(text, sizeof text, "%.17g", value);  // every bit of the plan's double
    } else {
        fl::format_value(key, value, text, sizeof text);
    }
    return text;
}

}  // namespace

std::string type(Cell& cell, const std::string& line) {
    const std::string answer = cell.command(BoardId::kLearner, line);
    if (answer.rfind("error:", 0) == 0) {
        throw CellError("cell: the learner refused `" + line + "`: " + answer);
    }
    return answer;
}

void configure(Cell& cell, const fl::Parameters& want, fl::Parameters& held, bool all) {
    for (const fl::ConfigKey& key : fl::config_keys()) {
        const double value = key.get(want);
        if (all || value != key.get(held)) {
            type(cell, std::string("set ") + key.name + " " + value_text(key, value));
            key.set(held, value);
        }
    }
}

std::string status_lines(Cell& cell, BoardId board, const std::string& prefix) {
    const std::string status = cell.command(board, "status");
    std::string found;
    std::size_t at = 0;
    while (at < status.size()) {
        const std::size_t end = std::min(status.find('\n', at), status.size());
        if (status.compare(at, prefix.size(), prefix) == 0) {
            found += (found.empty() ? "" : "; ") + status.substr(at, end - at);
        }
        at = end + 1;
    }
    return found;
}

bool learner_idle(Cell& cell) {
    return cell.command(BoardId::kLearner, "status").find("state: idle") != std::string::npos;
}

bool await_idle(Cell& cell, engine::SimTime limit, Stop& stop, std::string* idle_status) {
    const engine::SimTime until = cell.now() + limit;
    engine::SimTime looked = cell.now();
    for (;;) {
        const std::string status = cell.command(BoardId::kLearner, "status");
        if (status.find("state: idle") != std::string::npos) {
            if (idle_status != nullptr) {
                *idle_status = status;
            }
            return true;
        }
        if (cell.now() - looked >= kOperatorRound) {
            looked = cell.now();
            attend_to_cell(cell);  // the last withdraw may have overloaded
        }
        if (cell.now() >= until) {
            stop.message = "the learner did not go idle after its series or probe";
            return false;
        }
        const engine::RunResult result = cell.run_until(cell.now() + 100 * engine::kMillisecond);
        if (result.reason != engine::StopReason::kTimeLimit) {
            stop.cell_stopped = true;
            stop.message = result.message;
            return false;
        }
    }
}

bool attend_to_cell(Cell& cell, bool* reset) {
    const std::string status = cell.command(BoardId::kLearner, "status");
    const bool awaiting = status.find("awaiting the servo") != std::string::npos;
    if (awaiting) {
        cell.command(BoardId::kForceIo, "ack");  // re-arms its overload abort
        cell.command(BoardId::kServo, "reset");
    }
    if (reset != nullptr) {
        *reset = awaiting;
    }
    return status.find("stopped: between assemblies") == std::string::npos;
}

bool peg_wedged(const std::string& learner_status) {
    return learner_status.find(std::string("stopped: between assemblies (") +
                               fl::to_string(protocol::AssemblyReason::kForceOverload) + ")") !=
           std::string::npos;
}

void free_wedged_peg(Cell& cell) {
    cell.cage().plant().remove_hole();
    cell.command(BoardId::kForceIo, "ack");
    cell.command(BoardId::kServo, "reset");
    // The servo, running again, finishes the withdraw the trip cut short: the operator
    // waits for the robot to stand before the next `start`, whose offset reset a late
    // move-done would cut short in turn.
    const engine::SimTime until = cell.now() + kStandLimit;
    while (status_lines(cell, BoardId::kServo, "move ").find(" not done") != std::string::npos &&
           cell.now() < until) {
        const engine::RunResult result = cell.run_until(cell.now() + 100 * engine::kMillisecond);
        if (result.reason != engine::StopReason::kTimeLimit) {
            return;  // the cell stopped: the next command says so
        }
    }
}

engine::RunResult run_attended(Cell& cell, engine::SimTime deadline, const Cell::Done& done,
                               Attention* attention) {
    unsigned resets_in_a_row = 0;
    for (;;) {
        const engine::RunResult result =
            cell.run_until(std::min(deadline, cell.now() + kOperatorRound), done);
        if (result.reason != engine::StopReason::kTimeLimit || cell.now() >= deadline) {
            return result;
        }
        bool reset = false;
        const bool carries_on = attend_to_cell(cell, &reset);
        resets_in_a_row = reset ? resets_in_a_row + 1 : 0;
        if (!carries_on || resets_in_a_row >= kResetsForAStuckPeg) {
            if (attention != nullptr) {
                *attention = carries_on ? Attention::kPegStuck : Attention::kLearnerStopped;
            }
            return result;
        }
    }
}

}  // namespace mitpar::cell

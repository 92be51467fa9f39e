#include "learner/backtracking.hpp"

namespace mitpar::learner {

// Appendix D insert_new_data, as the text means it. Slips in the printed code:
//  - the `if (!match)` block sits inside the scan loop, so every non-matching entry makes
//    the new state overwrite the entry after it, and with an empty list the loop never
//    runs so nothing is ever added; the text says new states "are added to the end";
//  - at j == MAX_VISITED_STATES it only prints "out of visited states" and goes on writing
//    past the array; here a full table rejects the new state and keeps what is stored;
//  - it is called as insert_new_assembly_data(data_for_this_assembly) but defined as
//    insert_new_data() (no arguments).
BacktrackResult backtrack(const AssemblyRecord& record, StateTable& table) {
    BacktrackResult result;
    if (record.metrics.outcome != Outcome::kSuccess) {
        result.status = BacktrackStatus::kNotSuccessful;
        return result;
    }
    std::int32_t remaining = record.total_net_x;
    for (std::uint32_t i = 0; i < record.count; ++i) {
        const BranchPoint& point = record.points[i];
        bool was_new = false;
        if (table.record_distance(point.key, remaining, &was_new) == TableStatus::kOk) {
            ++(was_new ? result.added : result.updated);
        } else {
            ++result.rejected;
        }
        remaining -= point.net_x;
    }
    if (result.rejected != 0) {
        result.status = BacktrackStatus::kTableFull;
    } else if (record.dropped != 0) {
        result.status = BacktrackStatus::kRecordOverflow;
    }
    return result;
}

}  // namespace mitpar::learner

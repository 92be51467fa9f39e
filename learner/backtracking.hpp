#pragma once

#include <cstdint>

#include "learner/assembly_record.hpp"
#include "learner/state_table.hpp"

namespace mitpar::learner {

enum class BacktrackStatus : std::uint8_t {
    kOk,
    kNotSuccessful,   // only successful assemblies teach (Appendix D, block 7)
    kTableFull,       // some new states did not fit; all else was stored
    kRecordOverflow,  // the assembly had more branch points than the record holds
};

struct BacktrackResult {
    BacktrackStatus status = BacktrackStatus::kOk;
    std::uint32_t updated = 0;   // distances added to known states
    std::uint32_t added = 0;     // new states appended
    std::uint32_t rejected = 0;  // new states that did not fit
};

// §2.4.2 backtracking, Appendix D insert_new_data: branch point i gets its signed distance
// to the final position, sum_{j >= i} net_x[j] (sum_of_x_moves, less each move once it has
// been used), stored in chronological order.
BacktrackResult backtrack(const AssemblyRecord& record, StateTable& table);

}  // namespace mitpar::learner

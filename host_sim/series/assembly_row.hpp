#pragma once
// One finished assembly as the series files report it: its record and the PI1/PI2 window
// of eqs 4.1/4.2 starting at it (learner/metrics: 20 counted assemblies, zero-move ones
// left out).

#include <cstdint>
#include <optional>

#include "firmware/protocol/messages.hpp"

namespace mitpar::series {

struct AssemblyRow {
    protocol::AssemblyRecord record;    // a finishing record (never kStarted)
    std::uint64_t sim_duration_us = 0;  // the record's, or measured from its kStarted
    std::optional<double> pi1;          // of the window starting here; empty if zero-move, fewer
    std::optional<double> pi2;          // than 20 counted assemblies remain, or a 0 denominator
};

}  // namespace mitpar::series

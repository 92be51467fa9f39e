#pragma once
// Small hand-made series for the series tests (the values each test expects are worked
// out by hand in the test).

#include <cstdint>
#include <initializer_list>

#include "firmware/protocol/messages.hpp"
#include "host_sim/series/series_log.hpp"

namespace mitpar::series::testing {

using protocol::AssemblyOutcome;
using protocol::AssemblyReason;
using protocol::AssemblyRecord;
using protocol::BranchPointRecord;

inline AssemblyRecord finished(std::uint32_t number, std::uint32_t necessary, std::uint32_t total,
                               std::uint32_t fresh, std::uint32_t branch_points,
                               AssemblyOutcome outcome = AssemblyOutcome::kInserted,
                               AssemblyReason reason = AssemblyReason::kNone,
                               std::uint64_t duration_us = 0) {
    AssemblyRecord r;
    r.number = number;
    r.outcome = outcome;
    r.reason = reason;
    r.necessary_x_moves = necessary;
    r.total_x_moves = total;
    r.new_states = fresh;
    r.states_visited = branch_points;
    r.branch_points = branch_points;
    r.sim_duration_us = duration_us;
    return r;
}

inline AssemblyRecord started(std::uint32_t number) {
    AssemblyRecord r;
    r.number = number;
    r.outcome = AssemblyOutcome::kStarted;
    return r;
}

inline BranchPointRecord branch(std::uint32_t assembly, std::uint32_t index,
                                std::initializer_list<std::int32_t> key, std::int32_t net_x = 0,
                                std::int32_t net_theta = 0) {
    BranchPointRecord b;
    b.assembly = assembly;
    b.index = index;
    for (std::int32_t k : key) {
        b.key[b.key_count++] = k;
    }
    b.net_x = net_x;
    b.net_theta = net_theta;
    return b;
}

// The 80-assembly series of series_summary_test.cpp:
//   necessary X moves 1 each; total X moves 2 for assemblies 1..30, 1 after, 3 for 70;
//   branch points (= states visited) 2 for 1..30, 1 for 31..55, 2 for 56..80, 3 for 70;
//   new states 1 for 1..30, 0 after; assembly 40 zero-move (all counts 0);
//   assemblies 3 and 60 failed; branch point keys: 1: {1}x5 and {2}x5, 15: {1}x5 and
//   {3}x5, 25: {4}x5, 70: {2}x5 and {5}x5.
inline void feed_eighty(SeriesObserver& log) {
    std::uint64_t t = 0;
    for (std::uint32_t n = 1; n <= 80; ++n) {
        log.on_assembly(started(n), t);
        t += 10'000'000;
        const std::uint32_t total = n <= 30 ? 2 : (n == 70 ? 3 : 1);
        std::uint32_t bp = n <= 30 ? 2 : (n <= 55 ? 1 : 2);
        bp = n == 70 ? 3 : bp;
        const auto outcome =
            (n == 3 || n == 60) ? AssemblyOutcome::kFailed : AssemblyOutcome::kInserted;
        if (n == 40) {
            log.on_assembly(finished(n, 0, 0, 0, 0), t);
        } else {
            log.on_assembly(finished(n, 1, total, n <= 30 ? 1 : 0, bp, outcome), t);
        }
        switch (n) {
            case 1:
                log.on_branch_point(branch(n, 0, {1, 1, 1, 1, 1}));
                log.on_branch_point(branch(n, 1, {2, 2, 2, 2, 2}));
                break;
            case 15:
                log.on_branch_point(branch(n, 0, {1, 1, 1, 1, 1}));
                log.on_branch_point(branch(n, 1, {3, 3, 3, 3, 3}));
                break;
            case 25:
                log.on_branch_point(branch(n, 0, {4, 4, 4, 4, 4}));
                break;
            case 70:
                log.on_branch_point(branch(n, 0, {2, 2, 2, 2, 2}));
                log.on_branch_point(branch(n, 1, {5, 5, 5, 5, 5}));
                break;
            default:
                break;
        }
    }
}

}  // namespace mitpar::series::testing

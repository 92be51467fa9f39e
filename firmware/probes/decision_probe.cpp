// The decision probe: the learner's branch-point decision on a filled table, on the
// board, between marks the host times (decision_probe_marks.hpp). The table is the
// learner image's own (FixedStateTable<kLearnedStates>), filled through make_key from
// random measurements over the default configuration's state set and ranges, each state
// with 1 to 20 visits; at 300 states (what the thesis saw) and at the table's capacity:
//   - best_move (block 6: the lookup and the best move) at every state in the table and
//     at kNewStateDecisions states not in it;
//   - MoveDriver::step on kBranchPoints measurements that open a branch point (eq. 2.1,
//     the state key from the measured forces, best_move, the Θ directions, the first
//     corrective move).
// Each table's counts are printed; the image returns to the monitor with status 0, or 1
// if a step did not open its branch point.
#include <cstdint>
#include <cstdio>

#include "firmware/learner/learner_image.hpp"
#include "firmware/probes/decision_probe_marks.hpp"
#include "hal/boot_info.hpp"
#include "learner/config.hpp"
#include "learner/decisions.hpp"
#include "learner/move_driver.hpp"
#include "learner/random.hpp"
#include "learner/state_space.hpp"
#include "learner/state_table.hpp"

namespace lrn = mitpar::learner;
using mitpar::firmware::learner::kLearnedStates;
using mitpar::firmware::probes::TimedWork;

// noipa: every call stays, its arguments stacked as the ABI passes them, and the work
// between two marks is not moved across them.
extern "C" {
__attribute__((noipa)) void decision_probe_begin(std::uint32_t, std::uint32_t) {}
__attribute__((noipa)) void decision_probe_end() {}
}

namespace {

constexpr std::size_t kTableSizes[] = {300, kLearnedStates};
constexpr std::uint32_t kMarksOnly = 16;
constexpr std::uint32_t kNewStateDecisions = 256;
constexpr std::uint32_t kBranchPoints = 256;
constexpr std::uint32_t kDrawsPerState = 64;  // gives up on a state set with fewer states
constexpr std::uint32_t kMostVisits = 20;
constexpr std::int32_t kLargestDistance = 20;  // X increments either way
constexpr std::uint64_t kSeed = 1;

const lrn::LearnerConfig kConfig{};
lrn::FixedStateTable<kLearnedStates> table;
lrn::MoveDriver driver(kConfig, table, kSeed);
volatile std::int32_t sink;

void begin(TimedWork work) {
    decision_probe_begin(static_cast<std::uint32_t>(work),
                         static_cast<std::uint32_t>(table.size()));
}

double uniform_in(lrn::Random& random, const lrn::StateRange& range) {
    return range.min + (range.max - range.min) * random.uniform();
}

lrn::StateKey random_state(lrn::Random& random) {
    const lrn::StateRanges& r = kConfig.ranges;
    const lrn::StateSample sample{uniform_in(random, r[0]), uniform_in(random, r[1]),
                                  uniform_in(random, r[2]), uniform_in(random, r[3]),
                                  uniform_in(random, r[4]), uniform_in(random, r[5]),
                                  uniform_in(random, r[6])};
    return lrn::make_key(sample, kConfig.state_set, kConfig.ranges, kConfig.flexible_range);
}

std::int32_t random_distance(lrn::Random& random) {
    return static_cast<std::int32_t>(random.next_u32() % (2 * kLargestDistance + 1)) -
           kLargestDistance;
}

// Returns the draws it took.
std::uint32_t fill(std::size_t states, lrn::Random& random) {
    table.clear();
    std::uint32_t draws = 0;
    while (table.size() < states && draws < kDrawsPerState * states) {
        ++draws;
        const lrn::StateKey key = random_state(random);
        if (table.find(key) != nullptr) {
            continue;
        }
        const std::uint32_t visits = 1 + random.next_u32() % kMostVisits;
        for (std::uint32_t v = 0; v < visits; ++v) {
            if (table.record_distance(key, random_distance(random)) != lrn::TableStatus::kOk) {
                return draws;
            }
        }
    }
    return draws;
}

void time_known_states(lrn::Random& random) {
    for (std::size_t i = 0; i < table.size(); ++i) {
        const lrn::StateKey key = table.at(i).key;
        begin(TimedWork::kKnownState);
        const lrn::MoveAdvice advice = lrn::best_move(table, key, random);
        decision_probe_end();
        sink = advice.direction;
    }
}

std::uint32_t time_new_states(lrn::Random& random) {
    std::uint32_t timed = 0;
    for (std::uint32_t draw = 0; draw < kDrawsPerState * kNewStateDecisions; ++draw) {
        if (timed == kNewStateDecisions) {
            break;
        }
        const lrn::StateKey key = random_state(random);
        if (table.find(key) != nullptr) {
            continue;
        }
        begin(TimedWork::kNewState);
        const lrn::MoveAdvice advice = lrn::best_move(table, key, random);
        decision_probe_end();
        sink = advice.direction;
        ++timed;
    }
    return timed;
}

// Each from a new assembly: one measurement under the force limit on the NAP, then one
// over it an increment lower, with forces drawn over the state ranges (so the ΔF/ΔZ over
// that increment span theirs too) and Fz at twice the limit.
bool time_branch_points(lrn::Random& random) {
    const lrn::StateRanges& r = kConfig.ranges;
    const double z_range = r[6].max - r[6].min;
    for (std::uint32_t i = 0; i < kBranchPoints; ++i) {
        driver.begin_assembly();
        lrn::Measurement m{};
        m.z = r[6].min + kConfig.largest_z_error + z_range * random.uniform();
        driver.step(m);
        m.fx = uniform_in(random, r[0]);
        m.ftheta = uniform_in(random, r[2]);
        m.fz = 2.0 * kConfig.force_limit;
        m.z -= kConfig.increment_z;
        begin(TimedWork::kBranchPoint);
        const lrn::StepResult step = driver.step(m);
        decision_probe_end();
        sink = step.events;
        if ((step.events & lrn::event::kBranchPoint) == 0) {
            std::printf("decision probe: step %lu opened no branch point (events 0x%x)\n",
                        static_cast<unsigned long>(i), static_cast<unsigned>(step.events));
            return false;
        }
    }
    return true;
}

}  // namespace

int firmware_main(const mitpar::hal::BootInfo&) {
    lrn::Random random(kSeed);
    for (std::uint32_t i = 0; i < kMarksOnly; ++i) {
        begin(TimedWork::kMarksOnly);
        decision_probe_end();
    }
    for (const std::size_t states : kTableSizes) {
        const std::uint32_t draws = fill(states, random);
        time_known_states(random);
        const std::uint32_t fresh = time_new_states(random);
        if (!time_branch_points(random)) {
            return 1;
        }
        std::printf(
            "decision probe: %lu states of %lu (%lu draws): %lu known, %lu new, %lu branch "
            "points\n",
            static_cast<unsigned long>(table.size()), static_cast<unsigned long>(states),
            static_cast<unsigned long>(draws), static_cast<unsigned long>(table.size()),
            static_cast<unsigned long>(fresh), static_cast<unsigned long>(kBranchPoints));
    }
    return 0;
}

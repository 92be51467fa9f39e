// The learner service's own settings (the algorithm's are learner::LearnerConfig).
#pragma once

#include <cstdint>

#include "hal/time.hpp"

namespace mitpar::firmware::learner {

struct ServiceSettings {
    // First set point of every assembly: the peg above the hole, clear of contact (grip
    // frame, in and rad). The driver starts from where this move settles.
    double start_x = 0.0;
    double start_z = 1.0;
    double start_theta = 0.0;
    // The withdraw move after a failed or aborted assembly goes straight up to here.
    double retract_z = 1.0;
    // A `probe` approach that has gone this far down the NAP without meeting the force
    // limit gives up (in).
    double probe_travel = 8.0;
    // Assembly k of a series draws with seed_for(seed, k): same seed, same series.
    std::uint64_t seed = 1;
    // The servo's watchdog trips on a heartbeat older than 50 ms (servo axis_config.cpp):
    // five beats per timeout, so one late pass cannot trip it.
    hal::Microseconds heartbeat_period = 10000;
    // A move, offset reset or withdraw not answered by a Settled within this long ends the
    // series (kNoAnswer): a peer that stopped answering must not hold the learner for ever.
    // The slowest honest answer is force_io's own settle timeout after a servo move.
    hal::Microseconds answer_timeout = 20'000'000;
};

inline constexpr std::uint32_t kMaxSeriesLength = 10000;
inline constexpr std::uint32_t kMaxProbeApproaches = 100;

}  // namespace mitpar::firmware::learner

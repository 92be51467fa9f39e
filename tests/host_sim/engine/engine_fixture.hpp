// A cage on the coke-can plant with a scheduler, for the engine's tests.
#pragma once

#include <cstdint>

#include "host_sim/engine/cage.hpp"
#include "host_sim/engine/scheduler.hpp"
#include "host_sim/plant/presets.hpp"

namespace mitpar::engine::test {

struct Rig {
    explicit Rig(std::uint64_t seed = 1, SchedulerConfig config = {})
        : cage(plant::preset("coke_can"), seed), scheduler(cage, config) {}
    Cage cage;
    Scheduler scheduler;
};

}  // namespace mitpar::engine::test

// A cage on the coke-can plant with a scheduler, for the engine's tests.
#pragma once

#include <cstdint>

#include "host_sim/engine/cage_model.hpp"
#include "host_sim/engine/scheduler.hpp"
#include "host_sim/plant/presets.hpp"
#include "tests/host_sim/engine/dummy_images.hpp"

namespace mitpar::engine::test {

struct Rig {
    explicit Rig(std::uint64_t seed = 1, SchedulerConfig config = {})
        : cage(plant::preset("coke_can"), seed), scheduler(cage, config) {}
    CageModel cage;
    Scheduler scheduler;
};

// Two scripted images (no tick) on two boards, attached to a rig's scheduler.
struct ScriptedPair {
    ScriptedPair(Rig& rig, hal::BoardId first_board, hal::BoardId second_board)
        : first(rig.cage.processor(first_board)),
          second(rig.cage.processor(second_board)),
          first_runner("first", first, rig.cage.processor(first_board), nullptr),
          second_runner("second", second, rig.cage.processor(second_board), nullptr) {
        rig.scheduler.attach(first_board, first_runner);
        rig.scheduler.attach(second_board, second_runner);
    }
    ScriptedImage first;
    ScriptedImage second;
    ImageAdapter<ScriptedImage> first_runner;
    ImageAdapter<ScriptedImage> second_runner;
};

}  // namespace mitpar::engine::test

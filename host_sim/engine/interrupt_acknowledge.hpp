// What a processor board's CPU sees of the cage's interrupts when it looks as a 68020
// does: the highest request up among the board's routes (cage_table.hpp kIrqRoutes, each
// at its route's level) and the vector the interrupt acknowledge of that request fetches
// from its model (a PI/T's vector register or its autovector, the mailbox's vector). For
// the engines that run the images' own interrupt entries: the boot harness's devices and
// the emulated CPUs.
#pragma once

#include <cstdint>

#include "board/cage/cage_table.hpp"
#include "hal/board_id.hpp"
#include "host_sim/engine/cage_model.hpp"

namespace mitpar::engine {

struct PendingInterrupt {
    unsigned level = 0;  // 1-7; 0: nothing pending
    std::uint8_t vector = 0;
};

// The routes of kIrqRoutes that go to the board, as a mask of raised_routes() bits.
std::uint32_t routes_of(hal::BoardId board);

// The vector the acknowledge of the route's request returns.
std::uint8_t acknowledge_vector(CageModel& cage, const board::cage::IrqRoute& route);

// The board's highest request now up ({} if none).
PendingInterrupt pending_interrupt(CageModel& cage, hal::BoardId board);

}  // namespace mitpar::engine

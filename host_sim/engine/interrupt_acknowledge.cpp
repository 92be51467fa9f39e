#include "host_sim/engine/interrupt_acknowledge.hpp"

#include <bit>
#include <iterator>

#include "board/ironics_iv3201a/board_table.hpp"

namespace mitpar::engine {

namespace cage = board::cage;

std::uint32_t routes_of(hal::BoardId board) {
    static_assert(std::size(cage::kIrqRoutes) <= 32, "the route mask is 32 bits");
    std::uint32_t routes = 0;
    for (std::size_t r = 0; r < std::size(cage::kIrqRoutes); ++r) {
        if (cage::kIrqRoutes[r].board == board) {
            routes |= std::uint32_t{1} << r;
        }
    }
    return routes;
}

std::uint8_t acknowledge_vector(CageModel& models, const cage::IrqRoute& route) {
    using cage::IrqSource;
    const auto timer = [&](unsigned pit) {
        const devices::Mc68230Model& model = models.pit(pit);
        return model.timer_vectored() ? model.timer_vector()
                                      : static_cast<std::uint8_t>(
                                            board::iv3201a::vector::kAutovectorBase + route.level);
    };
    switch (route.source) {
        case IrqSource::kServoTick:
            return timer(cage::kServoTickPit);
        case IrqSource::kForceIoTick:
            return timer(cage::kForceIoTickPit);
        case IrqSource::kJr3Port:
            return models.pit(cage::kJr3PortPit).port_vector();  // source H1: low bits 0
        case IrqSource::kMailbox:
            break;
    }
    return models.mailbox(route.board).vector();
}

PendingInterrupt pending_interrupt(CageModel& models, hal::BoardId board) {
    // The table lists each board's routes highest level first.
    const std::uint32_t up = models.raised_routes() & routes_of(board);
    if (up == 0) {
        return {};
    }
    const cage::IrqRoute& route = cage::kIrqRoutes[std::countr_zero(up)];
    return {route.level, acknowledge_vector(models, route)};
}

}  // namespace mitpar::engine

// The force/IO board's drivers, composed once for the board build and the host's cage:
// its MVME340 tick timer, the JR3 port on the MVME340's second PI/T and the DT1401's
// input lines (cage_table.hpp), their init and safe state. Buses provides tick(),
// jr3_port() and dt1401(): all MmioBus on the board (force_io_board.cpp), each model's
// window on the host (host_sim/engine/cage_model.cpp).
#pragma once

#include <type_traits>
#include <utility>

#include "board/cage/cage_table.hpp"
#include "board/cage/init_result.hpp"
#include "board/dt1401/digital_io.hpp"
#include "board/mvme340/jr3_port.hpp"
#include "board/mvme340/timer_tick.hpp"
#include "hal/platform.hpp"

namespace mitpar::board::cage {

template <class Buses>
class ForceIoDrivers {
  public:
    using TickBus = std::remove_reference_t<decltype(std::declval<Buses&>().tick())>;
    using PortBus = std::remove_reference_t<decltype(std::declval<Buses&>().jr3_port())>;
    using Dt1401Bus = std::remove_reference_t<decltype(std::declval<Buses&>().dt1401())>;

    // Takes addresses only: a static instance's constructor does no I/O.
    explicit ForceIoDrivers(Buses& buses)
        : tick(buses.tick(), kForceIoTickConfig),
          jr3_port(buses.jr3_port(), kJr3PortConfig),
          digital_io(buses.dt1401(), kForceIoDigitalConfig) {}

    // The digital I/O is never initialised here: the servo board drives the latch.
    InitResult init() {
        InitResult result;
        init_step(result, "JR3 port", jr3_port.init());
        return result;
    }

    // Nothing of this board may interrupt once the image has left.
    void safe_state() {
        tick.stop();
        jr3_port.shutdown();
    }

    hal::ForceIoPlatform platform(const hal::ProcessorPlatform& processor) {
        return {processor, tick, jr3_port, digital_io};
    }

    mvme340::Mc68230Tick<TickBus> tick;
    mvme340::Mc68230Jr3Port<PortBus> jr3_port;
    dt1401::Dt1401DigitalIo<Dt1401Bus> digital_io;
};

}  // namespace mitpar::board::cage

// The force/IO board's platform (hal::board_force_io_platform): its MVME340 tick timer,
// the JR3 port on the MVME340's second PI/T and the DT1401's input lines, as the host's
// cage wires them (host_sim/engine/cage.cpp), on MmioBus. The tick and the port
// interrupts are integer code (the image keeps the 68881 out of its ISRs), so their
// entries leave the FPU alone.
#include <type_traits>

#include "board/cage/cage_table.hpp"
#include "board/cage/processor_board.hpp"
#include "board/dt1401/digital_io.hpp"
#include "board/ironics_iv3201a/interrupts.hpp"
#include "board/ironics_iv3201a/runtime.hpp"
#include "board/mvme340/jr3_port.hpp"
#include "board/mvme340/tick_clock.hpp"
#include "board/mvme340/timer_tick.hpp"
#include "hal/board_platforms.hpp"

namespace mitpar::board::cage {
namespace {

namespace iv = iv3201a;

struct ForceIoBoard {
    ProcessorBoard cpu;
    mvme340::Mc68230Tick<MmioBus> tick{cpu.bus, kForceIoTickConfig};
    mvme340::TickClock<MmioBus> clock{tick, cpu.interrupts};
    mvme340::Mc68230Jr3Port<MmioBus> jr3_port{cpu.bus, mvme340::kJr3PortConfig};
    // The servo board drives the latch: this driver has no output lines and is never
    // initialised (cage_table.hpp).
    dt1401::Dt1401DigitalIo<MmioBus> digital_io{cpu.bus, kForceIoDigitalConfig};
    hal::ForceIoPlatform platform{cpu.platform(clock), tick, jr3_port, digital_io};
};
static_assert(std::is_trivially_destructible_v<ForceIoBoard>);

ForceIoBoard force_io;

// Nothing of this board may interrupt the monitor once the image has left.
void safe_state() {
    force_io.tick.stop();
    force_io.jr3_port.shutdown();
    force_io.cpu.mailbox.shutdown();
}

bool init_force_io_board() {
    constexpr const char* kBoard = "force_io";
    iv::set_safe_state_hook(&safe_state);
    return initialised(kBoard, "JR3 port", force_io.jr3_port.init()) &&
           initialised(kBoard, "mailbox", force_io.cpu.init()) &&
           initialised(kBoard, "JR3 port vector",
                       iv::install_driver_isr(mvme340::kJr3PortVector, force_io.jr3_port,
                                              iv::FpuContext::kUntouched)) &&
           initialised(kBoard, "tick vector",
                       iv::install_driver_isr(kForceIoTickVector, force_io.tick,
                                              iv::FpuContext::kUntouched));
}

}  // namespace
}  // namespace mitpar::board::cage

mitpar::hal::ForceIoPlatform* mitpar::hal::board_force_io_platform() {
    using namespace mitpar::board::cage;
    return platform_or_null(init_force_io_board(), force_io.platform);
}

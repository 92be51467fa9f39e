// The force/IO board's platform (hal::board_force_io_platform): the force/IO driver set
// (force_io_drivers.hpp) on MmioBus, its clock from its tick timer, the safe-state hook
// and the interrupt entries. The tick and the port interrupts are integer code (the image
// keeps the 68881 out of its ISRs), so their entries leave the FPU alone.
#include <type_traits>

#include "board/cage/force_io_drivers.hpp"
#include "board/cage/processor_board.hpp"
#include "board/ironics_iv3201a/interrupts.hpp"
#include "board/ironics_iv3201a/runtime.hpp"
#include "board/mvme340/tick_clock.hpp"
#include "hal/board_platforms.hpp"

namespace mitpar::board::cage {
namespace {

namespace iv = iv3201a;

// Every force/IO driver on the CPU's one bus.
struct ForceIoBoardBuses {
    MmioBus& tick() { return bus; }
    MmioBus& jr3_port() { return bus; }
    MmioBus& dt1401() { return bus; }
    MmioBus bus;
};

struct ForceIoBoard {
    ProcessorBoard cpu;
    ForceIoBoardBuses buses;
    ForceIoDrivers<ForceIoBoardBuses> drivers{buses};
    mvme340::TickClock<MmioBus> clock{drivers.tick, cpu.interrupts};
    hal::ForceIoPlatform platform{drivers.platform(cpu.platform(clock))};
};
static_assert(std::is_trivially_destructible_v<ForceIoBoard>);

ForceIoBoard force_io;

void safe_state() {
    force_io.drivers.safe_state();
    force_io.cpu.mailbox.shutdown();
}

bool init_force_io_board() {
    constexpr const char* kBoard = "force_io";
    iv::set_safe_state_hook(&safe_state);
    return initialised(kBoard, force_io.drivers.init()) &&
           initialised(kBoard, "mailbox", force_io.cpu.init()) &&
           initialised(kBoard, "JR3 port vector",
                       iv::install_driver_isr(kJr3PortConfig.vector, force_io.drivers.jr3_port,
                                              iv::FpuContext::kUntouched)) &&
           initialised(kBoard, "tick vector",
                       iv::install_driver_isr(kForceIoTickConfig.vector, force_io.drivers.tick,
                                              iv::FpuContext::kUntouched));
}

}  // namespace
}  // namespace mitpar::board::cage

mitpar::hal::ForceIoPlatform* mitpar::hal::board_force_io_platform() {
    using namespace mitpar::board::cage;
    return platform_or_null(init_force_io_board(), force_io.platform);
}

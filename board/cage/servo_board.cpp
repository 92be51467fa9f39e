// The servo board's platform (hal::board_servo_platform): the servo driver set
// (servo_drivers.hpp) on MmioBus, its clock from the tick timer, and what only a board
// does: the safe-state hook and the interrupt entries.
//
// Safety: the amplifier enables go low before anything else is touched (the driver
// set's init order), and the safe-state hook (amplifiers off, then every DAC at 0 V, then
// the tick stopped) runs on every way off the image: an unexpected exception or a fatal
// stop before its report, the monitor's bus-error, trace and breakpoint vectors before
// the monitor, and the image's own return.
#include <type_traits>

#include "board/cage/processor_board.hpp"
#include "board/cage/servo_drivers.hpp"
#include "board/ironics_iv3201a/interrupts.hpp"
#include "board/ironics_iv3201a/runtime.hpp"
#include "board/mvme340/tick_clock.hpp"
#include "hal/board_platforms.hpp"

namespace mitpar::board::cage {
namespace {

namespace iv = iv3201a;

// Every servo driver on the CPU's one bus.
struct ServoBoardBuses {
    MmioBus& tick() { return bus; }
    MmioBus& encoder_card(unsigned) { return bus; }
    MmioBus& dt1406() { return bus; }
    MmioBus& dt1401() { return bus; }
    MmioBus& vme() { return bus; }
    MmioBus bus;
};

struct ServoBoard {
    ProcessorBoard cpu;
    ServoBoardBuses buses;
    ServoDrivers<ServoBoardBuses> drivers{buses};
    mvme340::TickClock<MmioBus> clock{drivers.tick, cpu.interrupts};
    hal::ServoPlatform platform{drivers.platform(cpu.platform(clock))};
};
// Never destroyed: no exit-time registration.
static_assert(std::is_trivially_destructible_v<ServoBoard>);

// Static: its constructor only takes addresses (start-up runs it, interrupts masked).
ServoBoard servo;

void safe_state() {
    servo.drivers.safe_state();
    servo.cpu.mailbox.shutdown();
}

bool init_servo_board() {
    constexpr const char* kBoard = "servo";
    iv::set_safe_state_hook(&safe_state);
    iv::chain_monitor_vectors_through_safe_state();
    // The tick's body is the integer PD law and keeps off the 68881
    // (firmware/servo/servo_controller.hpp): the entry saves the integer registers only.
    return initialised(kBoard, servo.drivers.init()) &&
           initialised(kBoard, "mailbox", servo.cpu.init()) &&
           initialised(kBoard, "tick vector",
                       iv::install_driver_isr(kServoTickConfig.vector, servo.drivers.tick,
                                              iv::FpuContext::kUntouched));
}

}  // namespace
}  // namespace mitpar::board::cage

mitpar::hal::ServoPlatform* mitpar::hal::board_servo_platform() {
    using namespace mitpar::board::cage;
    return platform_or_null(init_servo_board(), servo.platform);
}

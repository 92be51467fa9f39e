// The servo board's platform (hal::board_servo_platform): the MVME340 tick timer, the
// Whedco cards, the DT1406 axis DACs, the DT1401 ADC, DACs and amplifier enables, as
// the host's cage wires them (host_sim/engine/cage.cpp), on MmioBus.
//
// Safety: the amplifier enables go low before anything else is touched, and the
// safe-state hook (amplifiers off, then every DAC at 0 V, then the tick stopped) runs
// on every way off the image: an unexpected exception or a fatal stop before its report,
// the monitor's bus-error, trace and breakpoint vectors before the monitor, and the
// image's own return. The IV-3273 bus time-out turns a dead I/O board into a bus error
// (and so into the safe state) instead of a hung tick.
#include <type_traits>

#include "board/cage/cage_table.hpp"
#include "board/cage/processor_board.hpp"
#include "board/dt1401/analog_input.hpp"
#include "board/dt1401/analog_output.hpp"
#include "board/dt1401/digital_io.hpp"
#include "board/dt1406/analog_output.hpp"
#include "board/ironics_iv3201a/interrupts.hpp"
#include "board/ironics_iv3201a/runtime.hpp"
#include "board/ironics_iv3273/system_controller.hpp"
#include "board/mvme340/tick_clock.hpp"
#include "board/mvme340/timer_tick.hpp"
#include "board/whedco_encoder/encoder_card.hpp"
#include "hal/board_platforms.hpp"

namespace mitpar::board::cage {
namespace {

namespace iv = iv3201a;

struct ServoBoard {
    ProcessorBoard cpu;
    mvme340::Mc68230Tick<MmioBus> tick{cpu.bus, mvme340::kTickConfig};
    mvme340::TickClock<MmioBus> clock{tick, cpu.interrupts};
    whedco::WhedcoEncoderCard<MmioBus> cards[whedco::kCards]{{cpu.bus, whedco::card_config(0)},
                                                             {cpu.bus, whedco::card_config(1)},
                                                             {cpu.bus, whedco::card_config(2)}};
    dt1406::Dt1406AnalogOutput<MmioBus> axis_dacs{cpu.bus};
    dt1401::Dt1401AnalogOutput<MmioBus> aux_dacs{cpu.bus};
    dt1401::Dt1401AnalogInput<MmioBus> adc{cpu.bus};
    dt1401::Dt1401DigitalIo<MmioBus> amplifier_io{cpu.bus};
    iv3273::SystemController<MmioBus> system_controller{cpu.bus};
    hal::ServoPlatform platform{cpu.platform(clock),
                                tick,
                                {&cards[0], &cards[1], &cards[2]},
                                axis_dacs,
                                aux_dacs,
                                adc,
                                amplifier_io,
                                {axis_wiring(0), axis_wiring(1), axis_wiring(2), axis_wiring(3),
                                 axis_wiring(4), axis_wiring(5)}};
};
// Never destroyed: no exit-time registration.
static_assert(std::is_trivially_destructible_v<ServoBoard>);

// Static: its constructor only takes addresses (start-up runs it, interrupts masked).
ServoBoard servo;

// Integer code only, no status checks: every write is tried whatever the others did.
void safe_state() {
    servo.amplifier_io.write_outputs(dt1401::kOutputLines, 0);
    servo.axis_dacs.init();  // every channel 0 V
    for (unsigned channel = 0; channel < dt1401::kDacChannels; ++channel) {
        servo.aux_dacs.write(channel, 0);
    }
    servo.tick.stop();
    servo.cpu.mailbox.shutdown();
}

bool init_servo_board() {
    constexpr const char* kBoard = "servo";
    iv::set_safe_state_hook(&safe_state);
    iv::chain_monitor_vectors_through_safe_state();
    if (!initialised(kBoard, "DT1401 amplifier enables", servo.amplifier_io.init()) ||
        !initialised(kBoard, "DT1406 axis DACs", servo.axis_dacs.init())) {
        return false;
    }
    std::uint32_t timeout_us = 0;
    if (!initialised(
            kBoard, "IV-3273 bus time-out",
            servo.system_controller.enable_bus_timeout(iv3273::kDefaultTimeoutUs, timeout_us))) {
        return false;
    }
    for (auto& card : servo.cards) {
        if (!initialised(kBoard, "Whedco encoder card", card.init())) {
            return false;
        }
    }
    // The tick's body is the PD law: the entry saves the 68881 around it.
    return initialised(kBoard, "DT1401 ADC", servo.adc.init()) &&
           initialised(kBoard, "mailbox", servo.cpu.init()) &&
           initialised(
               kBoard, "tick vector",
               iv::install_driver_isr(mvme340::kTickVector, servo.tick, iv::FpuContext::kSaved));
}

}  // namespace
}  // namespace mitpar::board::cage

mitpar::hal::ServoPlatform* mitpar::hal::board_servo_platform() {
    using namespace mitpar::board::cage;
    return platform_or_null(init_servo_board(), servo.platform);
}

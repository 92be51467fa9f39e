// What each image is written against: one bundle of HAL devices per processor board.
// A composition root builds it (the host cage from drivers on device models, the board
// start-up from the same drivers on MmioBus) with every driver initialised; the image
// only uses it. Freestanding, interfaces only.
#pragma once

#include <cstdint>

#include "hal/analog.hpp"
#include "hal/axis.hpp"
#include "hal/board_id.hpp"
#include "hal/console.hpp"
#include "hal/digital_io.hpp"
#include "hal/encoder.hpp"
#include "hal/interrupts.hpp"
#include "hal/mailbox.hpp"
#include "hal/parallel_port.hpp"
#include "hal/servo_axis_io.hpp"
#include "hal/shared_window.hpp"
#include "hal/time.hpp"

namespace mitpar::hal {

// What every processor board has: time, interrupt masking, its doorbell, its terminal,
// and the shared memory of the cage.
struct ProcessorPlatform {
    Clock& clock;
    InterruptControl& interrupts;
    Mailbox& mailbox;
    Console& console;
    SharedWindow own_dpram;                // this board's DPRAM, local view
    SharedWindow peer_dpram[kBoardCount];  // each board's DPRAM over VMEbus (index: BoardId)
    SharedWindow memory_board;             // the 2 MB dual-ported memory board
};

// Where one axis is wired, as the composition binds it: its encoder channel, its
// amplifier-command DAC channel and its amplifier-enable lines (on
// ServoPlatform::amplifier_io, active high).
struct AxisIo {
    EncoderBank* encoder;
    unsigned encoder_channel;
    AnalogOutput* dac;
    unsigned dac_channel;
    std::uint16_t amplifier_enable;
};

struct ServoPlatform : ProcessorPlatform {
    PeriodicTick& tick;  // the servo loop's hardware timer
    AxisIo axes[kAxisCount];
    AnalogOutput& aux_dacs;  // the converters' DACs no axis drives
    AnalogInput& adc;
    DigitalIo& amplifier_io;  // amplifier enables (outputs), limit switches (inputs)
    ServoAxisIo* axis_io;     // the axes' channels of `axes` at once; may be null
};

struct ForceIoPlatform : ProcessorPlatform {
    PeriodicTick& tick;       // the liveness and messaging poll
    ParallelInput& jr3_port;  // the JR3 word stream, one interrupt per word
    DigitalIo& digital_io;    // inputs only: the servo board drives the shared latch
};

struct LearnerPlatform : ProcessorPlatform {};

}  // namespace mitpar::hal

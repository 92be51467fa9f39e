// What each image is written against: one bundle of HAL devices per processor board.
// A composition root builds it (the host cage from drivers on device models, the board
// start-up from the same drivers on MmioBus) with every driver initialised; the image
// only uses it. Freestanding, interfaces only.
#pragma once

#include <cstdint>

#include "hal/analog.hpp"
#include "hal/board_id.hpp"
#include "hal/console.hpp"
#include "hal/digital_io.hpp"
#include "hal/encoder.hpp"
#include "hal/interrupts.hpp"
#include "hal/mailbox.hpp"
#include "hal/parallel_port.hpp"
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

inline constexpr unsigned kServoAxes = 6;  // X Y Z Spin Pan Tilt
inline constexpr unsigned kServoEncoderBanks = 3;

// Where one axis is wired: its encoder channel, its amplifier command DAC channel and its
// amplifier-enable line.
struct AxisWiring {
    unsigned encoder_bank;  // index into ServoPlatform::encoders
    unsigned encoder_channel;
    unsigned dac_channel;            // on ServoPlatform::axis_dacs
    std::uint16_t amplifier_enable;  // line mask on ServoPlatform::amplifier_io
};

struct ServoPlatform : ProcessorPlatform {
    PeriodicTick& tick;  // the servo loop's hardware timer
    EncoderBank* encoders[kServoEncoderBanks];
    AnalogOutput& axis_dacs;  // amplifier commands
    AnalogOutput& aux_dacs;
    AnalogInput& adc;
    DigitalIo& amplifier_io;  // amplifier enables (outputs), limit switches (inputs)
    AxisWiring axes[kServoAxes];
};

struct ForceIoPlatform : ProcessorPlatform {
    PeriodicTick& tick;       // the liveness and messaging poll
    ParallelInput& jr3_port;  // the JR3 word stream, one interrupt per word
    DigitalIo& digital_io;    // inputs only: the servo board drives the shared latch
};

struct LearnerPlatform : ProcessorPlatform {};

}  // namespace mitpar::hal

// The six-axis servo: one tick reads the encoders, estimates velocities, slews the set
// points, runs the PD laws, writes the DACs and lets the safety supervisor trip to the
// safe state (amplifiers off, every axis DAC at 0 V) on the same tick.
//
// REQUIREMENT, 68881 context: tick() uses the FPU. On the IV-3201A it runs from the
// timer interrupt, and an interrupt entry saves only the integer registers unless it is
// installed with FpuContext::kSaved (board/ironics_iv3201a/interrupts.hpp). The
// tick's ISR entry MUST save the 68881 state before calling tick() (FSAVE; if the frame
// is not null, FMOVEM.X FP0-FP7 and FMOVEM.L FPCR/FPSR/FPIAR) and restore it on the way
// out (FMOVEM, FRESTORE), or the interrupted code's floating-point state is corrupted.
// The alternative is to run tick() outside the interrupt, signalled by it.
//
// Context: set_target, note_heartbeat, note_overload, enable, disable, reset_trip and
// status run in the tick's context (the messaging receivers are polled on the tick,
// hal/messaging/channel.hpp) or with the tick masked (hal::CriticalSection). The
// constructor does no I/O; init() writes the safe state.
//
// Devices are a template parameter only so that a benchmark can measure the tick with
// the HAL calls devirtualised; the firmware uses ServoController (the HAL interfaces,
// instantiated once in servo_controller.cpp).
#pragma once

#include <array>
#include <cstdint>

#include "firmware/servo/axis_config.hpp"
#include "firmware/servo/dac_scale.hpp"
#include "firmware/servo/frozen_encoder_detector.hpp"
#include "firmware/servo/pd_law.hpp"
#include "firmware/servo/rate_limiter.hpp"
#include "firmware/servo/safety_supervisor.hpp"
#include "firmware/servo/servo_status.hpp"
#include "firmware/servo/velocity_estimator.hpp"
#include "hal/analog.hpp"
#include "hal/digital_io.hpp"
#include "hal/encoder.hpp"
#include "hal/status.hpp"
#include "hal/time.hpp"

namespace mitpar::firmware::servo {

// Where one axis is wired, as the composition binds it (board/cage/cage_table.hpp on the
// boards): its channel on ServoDevices::encoders, its amplifier-command DAC channel and
// its amplifier-enable lines on ServoDevices::dio (active high).
template <class Dac>
struct AxisDrive {
    Dac* dac = nullptr;
    unsigned dac_channel = 0;
    unsigned encoder_channel = 0;
    std::uint16_t amplifier_enable = 0;
};

template <class Dac>
using AxisDrives = std::array<AxisDrive<Dac>, kAxisCount>;

template <class Encoders, class Dac, class Dio>
struct ServoDevices {
    Encoders& encoders;
    Dio& dio;  // amplifier enables
    AxisDrives<Dac> axes;
};

template <class Encoders, class Dac, class Dio>
class BasicServoController {
  public:
    using Devices = ServoDevices<Encoders, Dac, Dio>;

    BasicServoController(const ServoConfig& config, const Devices& devices);

    // Checks the configuration and the wiring against the devices (channels exist, DACs
    // bipolar, no encoder channel, DAC channel or enable line shared by two axes, every
    // axis with an enable line), then writes the safe state. kInvalidArgument leaves the
    // controller uninitialised and writes nothing.
    hal::Status init();

    // Holds every axis where it is (set point = target = position) and turns the
    // amplifiers on. kNotReady when uninitialised or tripped (reset_trip() first).
    hal::Status enable(hal::Microseconds now);
    // Amplifiers off and DACs to 0 V without a trip.
    void disable();
    // Clears a latched trip; the amplifiers stay off until enable().
    void reset_trip();

    // New targets for all axes, in units; slewed at each axis's rate limit. kNotReady
    // unless running; kInvalidArgument (nothing changed) when any is outside travel.
    hal::Status set_target(const AxisPositions& target, std::uint32_t move_id);
    void note_heartbeat(std::uint32_t counter, hal::Microseconds now) {
        supervisor_.note_heartbeat(counter, now);
    }
    void note_overload() { supervisor_.note_overload(); }

    void tick(hal::Microseconds now);

    ServoState state() const { return state_; }
    const Trip& trip() const { return supervisor_.trip_record(); }
    std::uint32_t tick_count() const { return tick_; }
    ServoStatus status() const;

  private:
    struct Axis {
        AxisDrive<Dac> io;
        std::uint8_t index = 0;
        PdCoefficients pd{};
        DacScale scale{};
        float following_limit = 0.0f;  // counts
        float in_position = 0.0f;      // counts
        float unit_per_count = 0.0f;   // 1 / counts_per_unit, once, not per status
        VelocityEstimator estimator;
        RateLimiter limiter;
        FrozenEncoderDetector frozen;
        std::int32_t counts = 0;
        float following_error = 0.0f;  // counts
        float drive = 0.0f;
        std::int16_t dac_counts = 0;
    };

    hal::Status check_wiring();
    void read_encoders();
    void servo_axes();
    void write_drives();
    void go_safe();
    void trip_on_error(hal::Status status, const Axis& axis);

    ServoConfig config_;
    Encoders& encoders_;
    Dio& dio_;
    std::array<Axis, kAxisCount> axes_{};
    SafetySupervisor supervisor_;
    float tick_hz_ = 0.0f;
    std::uint16_t enable_mask_ = 0;
    ServoState state_ = ServoState::kUninitialised;
    AmplifierState amplifiers_ = AmplifierState::kOff;
    bool safe_confirmed_ = false;  // every safe-state write succeeded
    std::uint32_t tick_ = 0;
    std::uint32_t move_id_ = 0;
    hal::Microseconds now_ = 0;
};

using ServoController = BasicServoController<hal::EncoderBank, hal::AnalogOutput, hal::DigitalIo>;
using HalServoDevices = ServoDevices<hal::EncoderBank, hal::AnalogOutput, hal::DigitalIo>;

extern template class BasicServoController<hal::EncoderBank, hal::AnalogOutput, hal::DigitalIo>;

}  // namespace mitpar::firmware::servo

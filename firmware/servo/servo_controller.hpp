// The six-axis servo: one tick reads the encoders, estimates velocities, slews the set
// points, runs the PD laws, writes the DACs and lets the safety supervisor trip to the
// safe state (amplifiers off, every axis DAC at 0 V) on the same tick.
//
// Arithmetic: the tick is integer (fixed_point.hpp): encoder counts, Q8 set points and
// errors, Q16 velocities, the PD law straight in DAC counts; every limit is converted to
// those units once, in init(). Floats are in init(), set_target() (units to counts) and
// the conversions back to units (status(), position(), following_error()).
//
// 68881 context: nothing the tick runs (tick(), enable(), reset_trip(), note_*, motion(),
// readings()) touches the FPU, so the tick's ISR entry need not save it
// (board/cage/servo_board.cpp installs it with FpuContext::kUntouched). The float
// conversions (set_target(), status(), targets(), position(), following_error(),
// positions_and_errors(), to_units()) run in the background with the tick masked, or in
// init(). A float added to the tick's path needs the tick installed with
// FpuContext::kSaved again (board/ironics_iv3201a/interrupts.hpp).
//
// Context: set_target, note_heartbeat, note_overload, enable, disable, reset_trip,
// targets, readings and status run in the tick's context (the messaging receivers are polled on the
// tick, hal/messaging/channel.hpp) or with the tick masked (hal::CriticalSection). The constructor
// does no I/O; init() writes the safe state.
//
// Devices are a template parameter only so that a benchmark can measure the tick with
// the HAL calls devirtualised; the firmware uses ServoController (the HAL interfaces,
// instantiated once in servo_controller.cpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/servo/axis_config.hpp"
#include "firmware/servo/dac_scale.hpp"
#include "firmware/servo/fixed_point.hpp"
#include "firmware/servo/frozen_encoder_detector.hpp"
#include "firmware/servo/pd_law.hpp"
#include "firmware/servo/rate_limiter.hpp"
#include "firmware/servo/safety_supervisor.hpp"
#include "firmware/servo/servo_status.hpp"
#include "firmware/servo/velocity_estimator.hpp"
#include "hal/analog.hpp"
#include "hal/digital_io.hpp"
#include "hal/encoder.hpp"
#include "hal/servo_axis_io.hpp"
#include "hal/status.hpp"
#include "hal/time.hpp"

namespace mitpar::firmware::servo {

// Where one axis is wired, as the composition binds it (board/cage/cage_table.hpp on the
// boards): its encoder channel, its amplifier-command DAC channel and its amplifier-enable
// lines on ServoDevices::dio (active high). Each axis holds its own devices, so the tick
// reaches a channel in one call.
template <class Encoders, class Dac>
struct AxisDrive {
    Encoders* encoder = nullptr;
    unsigned encoder_channel = 0;
    Dac* dac = nullptr;
    unsigned dac_channel = 0;
    std::uint16_t amplifier_enable = 0;
};

template <class Encoders, class Dac>
using AxisDrives = std::array<AxisDrive<Encoders, Dac>, kAxisCount>;

template <class Encoders, class Dac, class Dio>
struct ServoDevices {
    Dio& dio;  // amplifier enables
    AxisDrives<Encoders, Dac> axes;
};

template <class Encoders, class Dac, class Dio>
class BasicServoController {
  public:
    using Devices = ServoDevices<Encoders, Dac, Dio>;

    // axis_io, when given, is every axis's encoder and DAC of `devices` at once (the
    // platform's, hal/servo_axis_io.hpp): the tick reads and writes through it, one call
    // each; init(), enable() and the safe state use the per-axis devices.
    BasicServoController(const ServoConfig& config, const Devices& devices,
                         hal::ServoAxisIo* axis_io = nullptr);

    // Checks the configuration and the wiring against the devices (channels exist, DACs
    // bipolar, no encoder channel, DAC channel or enable line shared by two axes, every
    // axis with an enable line), then writes the safe state. kInvalidArgument leaves the
    // controller uninitialised and writes nothing.
    hal::Status init();

    // Holds every axis where it is (set point = target = position) and turns the
    // amplifiers on. kNotReady when uninitialised or tripped (reset_trip() first).
    hal::Status enable(hal::Microseconds now);
    // The same, holding every axis at the reading the last tick() took instead of reading
    // the encoders again (kNotReady also when that tick did not read every axis): for the
    // tick, which has just read them. The axes are servoed from the next tick on.
    hal::Status enable_at_last_reading(hal::Microseconds now);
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
    AmplifierState amplifiers() const { return amplifiers_; }
    const Trip& trip() const { return supervisor_.trip_record(); }
    std::uint32_t tick_count() const { return tick_; }
    std::uint32_t move_id() const { return move_id_; }
    hal::Microseconds heartbeat_age() const { return supervisor_.heartbeat_age(now_); }
    // Every axis in engineering units: for the console and tests, not for every tick.
    ServoStatus status() const;

    // motion() of `axes` word by word, into arrays of N (a move-done sample): bit i of the
    // result is axes[i] at its target.
    template <std::size_t N>
    std::uint32_t motions(const std::array<unsigned, N>& axes, std::int32_t* counts,
                          std::int32_t* velocity_q16, std::int32_t* error_q8) const {
        std::uint32_t at_target = 0;
        for (unsigned i = 0; i < N; ++i) {
            const Axis& a = axes_[axes[i]];
            counts[i] = a.counts;
            velocity_q16[i] = a.estimator.velocity_q16();
            error_q8[i] = a.following_error_q8;
            at_target |= a.limiter.at_target() ? 1u << i : 0u;
        }
        return at_target;
    }
    // One axis as the tick sees it, in counts (cheap: for a check on every tick).
    AxisMotion motion(unsigned axis) const {
        const Axis& a = axes_[axis];
        return {a.counts, a.estimator.velocity_q16(), a.following_error_q8, a.limiter.at_target()};
    }
    // One axis in units, from the latest reading (a few 68881 operations each).
    float position(unsigned axis) const {
        return static_cast<float>(axes_[axis].counts) * axes_[axis].unit_per_count;
    }
    // A reading of the axis in units.
    float position_at(unsigned axis, std::int32_t counts) const {
        return static_cast<float>(counts) * axes_[axis].unit_per_count;
    }
    // Set point - position; a tripped axis shows how far it has drifted (up to kMaxErrorQ8).
    float following_error(unsigned axis) const {
        return static_cast<float>(axes_[axis].following_error_q8) * axes_[axis].unit_per_q8;
    }
    // Every axis's position and following error in units (kAxisCount each), in one pass:
    // what a published status carries. A reading or an error the same as at the last call
    // reuses that call's float (a conversion is three 68881 operations; an idle axis's
    // values do not change between publishes).
    void positions_and_errors(float* position, float* following_error);
    // The targets as last accepted (or held at enable(), converted here: enable() runs on
    // the tick, which keeps off the FPU), units.
    AxisPositions targets() const;
    // Every axis's latest reading and following error in counts: what a status is made of,
    // taken with the tick masked and converted to units outside it (to_units()).
    AxisReadings readings() const;
    void readings(AxisReadings& out) const;
    // `readings` in units, as positions_and_errors() converts them (kAxisCount each).
    void to_units(const AxisReadings& readings, float* position, float* following_error) const;

  private:
    struct Axis {
        AxisDrive<Encoders, Dac> io;
        std::uint8_t index = 0;
        PdCoefficients pd{};
        DacScale scale{};
        std::int32_t following_limit_q8 = 0;  // |error| above trips
        std::int32_t in_position_q8 = 0;      // |error| at or below is in position
        float q8_per_unit = 0.0f;             // targets to Q8 counts
        float unit_per_count = 0.0f;          // 1 / counts_per_unit, once, not per status
        float unit_per_q8 = 0.0f;
        VelocityEstimator estimator;
        RateLimiter limiter;
        FrozenEncoderDetector frozen;
        std::int32_t counts = 0;
        // Set point - the latest reading, saturated at +-kMaxErrorQ8: the set point itself.
        std::int32_t following_error_q8 = 0;
        std::int16_t dac_counts = 0;
        // positions_and_errors()'s last conversions (0 is 0.0 at any scale).
        std::int32_t held_counts = 0;  // the reading enable() held the target at
        std::int32_t converted_counts = 0;
        float converted_position = 0.0f;
        std::int32_t converted_error_q8 = 0;
        float converted_error = 0.0f;
    };

    hal::Status check_wiring();
    hal::Status hold_and_switch_on(hal::Microseconds now);
    // Parts of tick(), inlined there: a call and its register saves cost the tick more
    // than they save in code.
    [[gnu::always_inline]] inline void sense_axes(bool servoing);
    [[gnu::always_inline]] inline void sense_axis(Axis& axis, std::int32_t counts, bool servoing);
    [[gnu::always_inline]] inline void write_drives();
    void go_safe();
    void trip_on_error(hal::Status status, const Axis& axis);

    ServoConfig config_;
    Dio& dio_;
    hal::ServoAxisIo* axis_io_;
    std::array<Axis, kAxisCount> axes_{};
    AxisPositions targets_{};
    bool targets_held_ = false;  // targets() is held_counts: enable() ran since set_target()
    SafetySupervisor supervisor_;
    float tick_hz_ = 0.0f;
    std::uint16_t enable_mask_ = 0;
    ServoState state_ = ServoState::kUninitialised;
    AmplifierState amplifiers_ = AmplifierState::kOff;
    bool safe_confirmed_ = false;  // every safe-state write succeeded
    bool all_read_ = false;        // the last tick read every axis
    std::uint32_t tick_ = 0;
    std::uint32_t move_id_ = 0;
    hal::Microseconds now_ = 0;
};

using ServoController = BasicServoController<hal::EncoderBank, hal::AnalogOutput, hal::DigitalIo>;
using HalServoDevices = ServoDevices<hal::EncoderBank, hal::AnalogOutput, hal::DigitalIo>;
using HalAxisDrives = AxisDrives<hal::EncoderBank, hal::AnalogOutput>;

extern template class BasicServoController<hal::EncoderBank, hal::AnalogOutput, hal::DigitalIo>;

}  // namespace mitpar::firmware::servo

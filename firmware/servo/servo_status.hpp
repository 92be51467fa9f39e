// A snapshot of the servo for the `status` command and the other boards: per-axis
// state in engineering units, the amplifiers, the latched trip and the tick count; and
// one axis in counts, as the tick itself sees it.
#pragma once

#include <array>
#include <cstdint>

#include "firmware/servo/axis_config.hpp"
#include "firmware/servo/trip.hpp"
#include "hal/time.hpp"

namespace mitpar::firmware::servo {

enum class ServoState : std::uint8_t {
    kUninitialised,  // init() not run or failed: nothing has been written
    kDisabled,       // amplifiers off, waiting for enable()
    kRunning,        // amplifiers on, servoing
    kTripped,        // amplifiers off, latched until reset_trip()
};

// What the digital I/O was last told; kUnknown when that write failed (the controller
// retries the off state every tick).
enum class AmplifierState : std::uint8_t { kOff, kOn, kUnknown };

// In the tick's own units (fixed_point.hpp), for checks that run on every tick.
struct AxisMotion {
    std::int32_t counts = 0;        // the latest reading
    std::int32_t velocity_q16 = 0;  // estimated, counts per tick
    std::int32_t error_q8 = 0;      // set point - the reading
    bool at_target = false;         // the set point has reached the target
};

// Every axis's latest reading and following error (set point - reading, Q8 counts).
struct AxisReadings {
    std::array<std::int32_t, kAxisCount> counts{};
    std::array<std::int32_t, kAxisCount> following_error_q8{};
};

struct AxisStatus {
    const char* name = "";
    const char* unit = "";
    std::int32_t counts = 0;
    float position = 0.0f;  // units
    float velocity = 0.0f;  // units/s, estimated
    float set_point = 0.0f;
    float target = 0.0f;
    float following_error = 0.0f;  // set point - position
    float drive_volts = 0.0f;
    std::int16_t dac_counts = 0;
    bool in_position = false;
};

struct ServoStatus {
    std::uint32_t tick = 0;
    ServoState state = ServoState::kUninitialised;
    AmplifierState amplifiers = AmplifierState::kOff;
    Trip trip{};
    std::uint32_t move_id = 0;  // the last accepted target
    bool move_done = false;     // every axis at its target and in position
    hal::Microseconds heartbeat_age_us = 0;
    std::array<AxisStatus, kAxisCount> axes{};
};

const char* to_string(ServoState state);
const char* to_string(AmplifierState state);

}  // namespace mitpar::firmware::servo

// Member definitions of BasicServoController, for its instantiations (the HAL one in
// servo_controller.cpp, devirtualised ones in benchmarks).
#pragma once

#include <math.h>

#include <array>

#include "firmware/servo/servo_controller.hpp"

namespace mitpar::firmware::servo {

static_assert(VelocityEstimator::kMaxStateQ16 <= kMaxLawVelocityQ16,
              "the estimator's velocity must be within the PD law's bound");

template <class E, class D, class I>
BasicServoController<E, D, I>::BasicServoController(const ServoConfig& config,
                                                    const Devices& devices,
                                                    hal::ServoAxisIo* axis_io)
    : config_(config),
      dio_(devices.dio),
      axis_io_(axis_io),
      supervisor_(config.heartbeat_timeout_us) {
    for (unsigned i = 0; i < kAxisCount; ++i) {
        axes_[i].io = devices.axes[i];
        axes_[i].index = static_cast<std::uint8_t>(i);
    }
}

template <class E, class D, class I>
hal::Status BasicServoController<E, D, I>::check_wiring() {
    std::uint16_t enables = 0;
    for (const Axis& axis : axes_) {
        const AxisDrive<E, D>& io = axis.io;
        if (io.dac == nullptr || io.dac_channel >= io.dac->channel_count() ||
            io.encoder == nullptr || io.encoder_channel >= io.encoder->channel_count() ||
            io.amplifier_enable == 0 || (enables & io.amplifier_enable) != 0) {
            return hal::Status::kInvalidArgument;
        }
        enables = static_cast<std::uint16_t>(enables | io.amplifier_enable);
        for (const Axis& other : axes_) {
            const bool same_dac = other.io.dac == io.dac && other.io.dac_channel == io.dac_channel;
            const bool same_encoder =
                other.io.encoder == io.encoder && other.io.encoder_channel == io.encoder_channel;
            if (other.index != axis.index && (same_dac || same_encoder)) {
                return hal::Status::kInvalidArgument;
            }
        }
    }
    return hal::Status::kOk;
}

template <class E, class D, class I>
hal::Status BasicServoController<E, D, I>::init() {
    if (validate(config_) != hal::Status::kOk || check_wiring() != hal::Status::kOk) {
        return hal::Status::kInvalidArgument;
    }
    tick_hz_ = 1.0e6f / static_cast<float>(config_.tick_period_us);
    const AlphaBetaGains gains = critically_damped_gains(config_.estimator_bandwidth_hz, tick_hz_);
    enable_mask_ = 0;
    for (Axis& axis : axes_) {
        const AxisConfig& c = config_.axes[axis.index];
        std::int16_t frozen_counts = 0;
        if (dac_scale_for(axis.io.dac->range(), axis.scale) != hal::Status::kOk ||
            pd_coefficients(c, tick_hz_, axis.scale, axis.pd) != hal::Status::kOk ||
            frozen_drive_counts(c.frozen, axis.scale, axis.pd.max_counts, frozen_counts) !=
                hal::Status::kOk) {
            return hal::Status::kInvalidArgument;
        }
        // validate() bounds both by kMaxFollowingErrorCounts, so Q8 they fit 32 bits.
        const auto q8_per_count = static_cast<float>(kPositionOne);
        axis.following_limit_q8 =
            round_to_int32(floorf(c.limits.following_error * c.counts_per_unit * q8_per_count));
        axis.in_position_q8 =
            round_to_int32(floorf(c.limits.in_position * c.counts_per_unit * q8_per_count));
        axis.q8_per_unit = c.counts_per_unit * q8_per_count;
        axis.unit_per_count = 1.0f / c.counts_per_unit;
        axis.unit_per_q8 = axis.unit_per_count / q8_per_count;
        axis.estimator.configure(gains);
        // validate() keeps a step below the following-error limit (so within the law's
        // bound); at least 1/256 count.
        const std::int32_t step =
            round_to_int32(c.limits.max_rate * c.counts_per_unit / tick_hz_ * q8_per_count);
        axis.limiter.configure(saturate(step, 1, kMaxLawRateQ8));
        axis.frozen.configure(frozen_counts, c.frozen.ticks);
        enable_mask_ = static_cast<std::uint16_t>(enable_mask_ | axis.io.amplifier_enable);
    }
    state_ = ServoState::kDisabled;
    go_safe();
    return safe_confirmed_ ? hal::Status::kOk : hal::Status::kBusError;
}

template <class E, class D, class I>
hal::Status BasicServoController<E, D, I>::enable(hal::Microseconds now) {
    if (state_ != ServoState::kDisabled || supervisor_.tripped()) {
        return hal::Status::kNotReady;
    }
    for (Axis& axis : axes_) {
        std::int32_t counts = 0;
        const hal::Status s = axis.io.encoder->read(axis.io.encoder_channel, counts);
        if (s != hal::Status::kOk) {
            trip_on_error(s, axis);
            go_safe();
            return s;
        }
        axis.counts = counts;
    }
    return hold_and_switch_on(now);
}

template <class E, class D, class I>
hal::Status BasicServoController<E, D, I>::enable_at_last_reading(hal::Microseconds now) {
    if (state_ != ServoState::kDisabled || supervisor_.tripped() || !all_read_) {
        return hal::Status::kNotReady;
    }
    return hold_and_switch_on(now);
}

template <class E, class D, class I>
hal::Status BasicServoController<E, D, I>::hold_and_switch_on(hal::Microseconds now) {
    for (Axis& axis : axes_) {
        axis.estimator.reset(axis.counts);
        axis.limiter.reset();
        axis.frozen.reset(axis.counts);
        axis.following_error_q8 = 0;
        axis.held_counts = axis.counts;
    }
    targets_held_ = true;
    const hal::Status s = dio_.write_outputs(enable_mask_, enable_mask_);
    if (s != hal::Status::kOk) {
        supervisor_.trip(TripCause::kHalError, kNoAxis, s, tick_);
        go_safe();
        return s;
    }
    supervisor_.arm(now);
    amplifiers_ = AmplifierState::kOn;
    state_ = ServoState::kRunning;
    return hal::Status::kOk;
}

template <class E, class D, class I>
void BasicServoController<E, D, I>::disable() {
    if (state_ == ServoState::kRunning) {
        state_ = ServoState::kDisabled;
    }
    supervisor_.disarm();
    go_safe();
}

template <class E, class D, class I>
void BasicServoController<E, D, I>::reset_trip() {
    supervisor_.reset();
    if (state_ == ServoState::kTripped) {
        state_ = ServoState::kDisabled;
    }
}

template <class E, class D, class I>
hal::Status BasicServoController<E, D, I>::set_target(const AxisPositions& target,
                                                      std::uint32_t move_id) {
    if (state_ != ServoState::kRunning) {
        return hal::Status::kNotReady;
    }
    if (first_axis_outside_travel(config_, target) != kAxisCount) {
        return hal::Status::kInvalidArgument;
    }
    // Inside travel, within kMaxTravelCounts (validate()): Q8 fits 32 bits, rounded to the
    // nearest 1/256 count with no range checks. The slew from the set point: a set point as
    // far from the travel as the travel's span is refused.
    std::array<std::int32_t, kAxisCount> remaining{};
    for (const Axis& axis : axes_) {
        const float q8 = target[axis.index] * axis.q8_per_unit;
        const auto target_q8 = static_cast<std::int32_t>(q8 >= 0.0f ? q8 + 0.5f : q8 - 0.5f);
        const std::int64_t slew =
            std::int64_t{target_q8} - (to_position_q8(axis.counts) + axis.following_error_q8);
        if (slew > kMaxSlewQ8 || slew < -kMaxSlewQ8) {
            return hal::Status::kInvalidArgument;
        }
        remaining[axis.index] = static_cast<std::int32_t>(slew);
    }
    for (Axis& axis : axes_) {
        axis.limiter.set_remaining(remaining[axis.index]);
    }
    targets_ = target;
    targets_held_ = false;
    move_id_ = move_id;
    return hal::Status::kOk;
}

template <class E, class D, class I>
void BasicServoController<E, D, I>::tick(hal::Microseconds now) {
    ++tick_;
    now_ = now;
    if (state_ == ServoState::kUninitialised) {
        return;
    }
    // The board's own inputs first (heartbeat, overload): a trip there stops the slewing
    // and the drives of this tick, as one found on an axis does.
    supervisor_.check(now, tick_);
    sense_axes(state_ == ServoState::kRunning && !supervisor_.tripped());
    if (state_ == ServoState::kRunning && !supervisor_.tripped()) {
        write_drives();
    }
    if (supervisor_.tripped()) {
        if (state_ != ServoState::kTripped) {
            state_ = ServoState::kTripped;
            go_safe();
        } else if (!safe_confirmed_) {
            go_safe();
        }
    } else if (!safe_confirmed_ && state_ == ServoState::kDisabled) {
        go_safe();
    }
}

template <class E, class D, class I>
void BasicServoController<E, D, I>::trip_on_error(hal::Status status, const Axis& axis) {
    supervisor_.trip(TripCause::kHalError, axis.index, status, tick_);
}

template <class E, class D, class I>
void BasicServoController<E, D, I>::sense_axes(bool servoing) {
    // One pass per axis (sense_axis()). Every check is made before any drive is written
    // (write_drives()): a fault found on this tick never gets one more tick of drive.
    if (axis_io_ != nullptr) {
        std::int32_t readings[kAxisCount];  // all of them, unless the read fails
        unsigned failed = 0;
        const hal::Status s = axis_io_->read_encoders(readings, failed);
        if (s != hal::Status::kOk) {
            // The tick trips: the axes are left as the last tick had them.
            trip_on_error(s, axes_[failed < kAxisCount ? failed : 0]);
            all_read_ = false;
            return;
        }
        if (servoing) {
#pragma GCC unroll 6
            for (Axis& axis : axes_) {
                sense_axis(axis, readings[axis.index], true);
            }
        } else {
            for (Axis& axis : axes_) {
                sense_axis(axis, readings[axis.index], false);
            }
        }
        all_read_ = true;
        return;
    }
    bool all_read = true;
    for (Axis& axis : axes_) {
        std::int32_t counts = 0;
        const hal::Status s = axis.io.encoder->read(axis.io.encoder_channel, counts);
        if (s != hal::Status::kOk) {
            trip_on_error(s, axis);
            all_read = false;
            continue;
        }
        sense_axis(axis, counts, servoing);
    }
    all_read_ = all_read;
}

template <class E, class D, class I>
void BasicServoController<E, D, I>::sense_axis(Axis& axis, std::int32_t counts, bool servoing) {
    // The reading, the estimator, the following error brought up to date, and while
    // servoing the set point's step and the axis's checks.
    axis.counts = counts;
    // The set point stays where it was: its error grows by what the axis moved.
    const std::int32_t moved = axis.estimator.update(counts);
    std::int32_t error = saturate(
        axis.following_error_q8 - saturate(moved, -kMaxMovedCounts, kMaxMovedCounts) * kPositionOne,
        -kMaxErrorQ8, kMaxErrorQ8);
    if (servoing) {
        // Within kMaxErrorQ8 + a step (fixed_point.hpp); saturated again on the next
        // reading.
        error += axis.limiter.step();
        if (error > axis.following_limit_q8 || error < -axis.following_limit_q8) {
            supervisor_.trip(TripCause::kFollowingError, axis.index, hal::Status::kOk, tick_);
        }
        // An unchanged reading is no count moved (a wrap-safe difference).
        if (axis.frozen.update_unchanged(moved == 0)) {
            supervisor_.trip(TripCause::kFrozenEncoder, axis.index, hal::Status::kOk, tick_);
        }
    }
    axis.following_error_q8 = error;
}

template <class E, class D, class I>
void BasicServoController<E, D, I>::write_drives() {
    if (axis_io_ != nullptr) {
        std::int16_t drives[kAxisCount];  // every axis's, below
#pragma GCC unroll 6
        for (Axis& axis : axes_) {
            axis.dac_counts = pd_counts(axis.pd, axis.following_error_q8, axis.limiter.rate_q8(),
                                        axis.estimator.velocity_q16());
            drives[axis.index] = axis.dac_counts;
            // Noted before the write: a write that fails trips, and the safe state notes 0.
            axis.frozen.note_drive(axis.dac_counts);
        }
        unsigned failed = kAxisCount;
        const hal::Status s = axis_io_->write_drives(drives, failed);
        if (s != hal::Status::kOk) {
            trip_on_error(s, axes_[failed < kAxisCount ? failed : 0]);
        }
        return;
    }
    for (Axis& axis : axes_) {
        axis.dac_counts = pd_counts(axis.pd, axis.following_error_q8, axis.limiter.rate_q8(),
                                    axis.estimator.velocity_q16());
        const hal::Status s = axis.io.dac->write(axis.io.dac_channel, axis.dac_counts);
        if (s != hal::Status::kOk) {
            trip_on_error(s, axis);
            return;
        }
        axis.frozen.note_drive(axis.dac_counts);
    }
}

template <class E, class D, class I>
void BasicServoController<E, D, I>::go_safe() {
    // Amplifiers first: with them off, whatever a DAC still holds drives nothing.
    const hal::Status s = dio_.write_outputs(enable_mask_, 0);
    amplifiers_ = s == hal::Status::kOk ? AmplifierState::kOff : AmplifierState::kUnknown;
    bool all_ok = s == hal::Status::kOk;
    for (Axis& axis : axes_) {
        axis.dac_counts = 0;
        axis.frozen.note_drive(0);
        all_ok = axis.io.dac->write(axis.io.dac_channel, 0) == hal::Status::kOk && all_ok;
    }
    safe_confirmed_ = all_ok;
}

template <class E, class D, class I>
void BasicServoController<E, D, I>::positions_and_errors(float* position, float* following_error) {
    for (Axis& axis : axes_) {
        if (axis.counts != axis.converted_counts) {
            axis.converted_counts = axis.counts;
            axis.converted_position = static_cast<float>(axis.counts) * axis.unit_per_count;
        }
        if (axis.following_error_q8 != axis.converted_error_q8) {
            axis.converted_error_q8 = axis.following_error_q8;
            axis.converted_error = static_cast<float>(axis.following_error_q8) * axis.unit_per_q8;
        }
        position[axis.index] = axis.converted_position;
        following_error[axis.index] = axis.converted_error;
    }
}

template <class E, class D, class I>
AxisPositions BasicServoController<E, D, I>::targets() const {
    if (!targets_held_) {
        return targets_;
    }
    AxisPositions held{};
    for (const Axis& axis : axes_) {
        held[axis.index] = static_cast<float>(axis.held_counts) * axis.unit_per_count;
    }
    return held;
}

template <class E, class D, class I>
AxisReadings BasicServoController<E, D, I>::readings() const {
    AxisReadings out;
    readings(out);
    return out;
}

template <class E, class D, class I>
void BasicServoController<E, D, I>::readings(AxisReadings& out) const {
    for (const Axis& axis : axes_) {
        out.counts[axis.index] = axis.counts;
        out.following_error_q8[axis.index] = axis.following_error_q8;
    }
}

template <class E, class D, class I>
void BasicServoController<E, D, I>::to_units(const AxisReadings& readings, float* position,
                                             float* following_error) const {
    for (const Axis& axis : axes_) {
        const unsigned i = axis.index;
        position[i] = static_cast<float>(readings.counts[i]) * axis.unit_per_count;
        following_error[i] = static_cast<float>(readings.following_error_q8[i]) * axis.unit_per_q8;
    }
}

template <class E, class D, class I>
ServoStatus BasicServoController<E, D, I>::status() const {
    ServoStatus out;
    out.tick = tick_;
    out.state = state_;
    out.amplifiers = amplifiers_;
    out.trip = supervisor_.trip_record();
    out.move_id = move_id_;
    out.heartbeat_age_us = heartbeat_age();
    bool done = true;
    for (const Axis& axis : axes_) {
        const AxisConfig& c = config_.axes[axis.index];
        AxisStatus& a = out.axes[axis.index];
        const float per_count = axis.unit_per_count;
        a.name = hal::name_of(hal::axis_at(axis.index));
        a.unit = c.unit;
        a.counts = axis.counts;
        a.position = position(axis.index);
        a.velocity = axis.estimator.velocity() * tick_hz_ * per_count;
        const std::int32_t error = axis.following_error_q8;
        const float set_point =
            static_cast<float>(axis.counts) + static_cast<float>(error) / kPositionOne;
        a.set_point = set_point * per_count;
        a.target = (set_point + static_cast<float>(axis.limiter.remaining_q8()) / kPositionOne) *
                   per_count;
        // From the latest reading, so a tripped axis shows how far it has drifted.
        a.following_error = following_error(axis.index);
        a.drive_volts = axis.scale.to_volts(axis.dac_counts);
        a.dac_counts = axis.dac_counts;
        a.in_position = state_ == ServoState::kRunning && axis.limiter.at_target() &&
                        error <= axis.in_position_q8 && error >= -axis.in_position_q8;
        done = done && a.in_position;
    }
    out.move_done = done;
    return out;
}

}  // namespace mitpar::firmware::servo

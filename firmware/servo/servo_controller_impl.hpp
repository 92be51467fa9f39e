// Member definitions of BasicServoController, for its instantiations (the HAL one in
// servo_controller.cpp, devirtualised ones in benchmarks).
#pragma once

#include "firmware/servo/servo_controller.hpp"

namespace mitpar::firmware::servo {

template <class E, class D, class I>
BasicServoController<E, D, I>::BasicServoController(const ServoConfig& config,
                                                    const Devices& devices)
    : config_(config),
      encoders_(devices.encoders),
      dio_(devices.dio),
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
        const AxisDrive<D>& io = axis.io;
        if (io.dac == nullptr || io.dac_channel >= io.dac->channel_count() ||
            io.encoder_channel >= encoders_.channel_count() || io.amplifier_enable == 0 ||
            (enables & io.amplifier_enable) != 0) {
            return hal::Status::kInvalidArgument;
        }
        enables = static_cast<std::uint16_t>(enables | io.amplifier_enable);
        for (const Axis& other : axes_) {
            const bool same_dac = other.io.dac == io.dac && other.io.dac_channel == io.dac_channel;
            const bool same_encoder = other.io.encoder_channel == io.encoder_channel;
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
        if (dac_scale_for(axis.io.dac->range(), axis.scale) != hal::Status::kOk) {
            return hal::Status::kInvalidArgument;
        }
        axis.pd = pd_coefficients(c, tick_hz_);
        if (axis.pd.limit_volts > axis.scale.max_volts) {
            axis.pd.limit_volts = axis.scale.max_volts;
        }
        axis.following_limit = c.limits.following_error * c.counts_per_unit;
        axis.in_position = c.limits.in_position * c.counts_per_unit;
        axis.unit_per_count = 1.0f / c.counts_per_unit;
        axis.estimator.configure(gains);
        axis.limiter.configure(c.limits.max_rate * c.counts_per_unit / tick_hz_);
        axis.frozen.configure(c.frozen);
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
        const hal::Status s = encoders_.read(axis.io.encoder_channel, counts);
        if (s != hal::Status::kOk) {
            trip_on_error(s, axis);
            go_safe();
            return s;
        }
        axis.counts = counts;
        axis.estimator.reset(counts);
        axis.limiter.reset(static_cast<float>(counts));
        axis.frozen.reset(counts);
        axis.following_error = 0.0f;
    }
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
    for (Axis& axis : axes_) {
        axis.limiter.set_target(target[axis.index] * config_.axes[axis.index].counts_per_unit);
    }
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
    read_encoders();
    supervisor_.check(now, tick_);
    if (state_ == ServoState::kRunning && !supervisor_.tripped()) {
        servo_axes();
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
void BasicServoController<E, D, I>::read_encoders() {
    for (Axis& axis : axes_) {
        std::int32_t counts = 0;
        const hal::Status s = encoders_.read(axis.io.encoder_channel, counts);
        if (s != hal::Status::kOk) {
            trip_on_error(s, axis);
            continue;
        }
        axis.counts = counts;
        axis.estimator.update(counts);
    }
}

template <class E, class D, class I>
void BasicServoController<E, D, I>::servo_axes() {
    // Every check before any drive is written: a fault found on this tick never gets
    // one more tick of drive.
    for (Axis& axis : axes_) {
        axis.following_error = axis.limiter.step() - static_cast<float>(axis.counts);
        if (axis.following_error > axis.following_limit ||
            axis.following_error < -axis.following_limit) {
            supervisor_.trip(TripCause::kFollowingError, axis.index, hal::Status::kOk, tick_);
        }
        if (axis.frozen.update(axis.counts)) {
            supervisor_.trip(TripCause::kFrozenEncoder, axis.index, hal::Status::kOk, tick_);
        }
    }
    if (!supervisor_.tripped()) {
        write_drives();
    }
}

template <class E, class D, class I>
void BasicServoController<E, D, I>::write_drives() {
    for (Axis& axis : axes_) {
        axis.drive =
            pd_volts(axis.pd, axis.following_error, axis.limiter.rate(), axis.estimator.velocity());
        axis.dac_counts = axis.scale.to_counts(axis.drive);
        const hal::Status s = axis.io.dac->write(axis.io.dac_channel, axis.dac_counts);
        if (s != hal::Status::kOk) {
            trip_on_error(s, axis);
            return;
        }
        axis.frozen.note_drive(axis.drive);
    }
}

template <class E, class D, class I>
void BasicServoController<E, D, I>::go_safe() {
    // Amplifiers first: with them off, whatever a DAC still holds drives nothing.
    const hal::Status s = dio_.write_outputs(enable_mask_, 0);
    amplifiers_ = s == hal::Status::kOk ? AmplifierState::kOff : AmplifierState::kUnknown;
    bool all_ok = s == hal::Status::kOk;
    for (Axis& axis : axes_) {
        axis.drive = 0.0f;
        axis.dac_counts = 0;
        axis.frozen.note_drive(0.0f);
        all_ok = axis.io.dac->write(axis.io.dac_channel, 0) == hal::Status::kOk && all_ok;
    }
    safe_confirmed_ = all_ok;
}

template <class E, class D, class I>
ServoStatus BasicServoController<E, D, I>::status() const {
    ServoStatus out;
    out.tick = tick_;
    out.state = state_;
    out.amplifiers = amplifiers_;
    out.trip = supervisor_.trip_record();
    out.move_id = move_id_;
    out.heartbeat_age_us = supervisor_.heartbeat_age(now_);
    bool done = true;
    for (const Axis& axis : axes_) {
        const AxisConfig& c = config_.axes[axis.index];
        AxisStatus& a = out.axes[axis.index];
        const float per_count = axis.unit_per_count;
        a.name = hal::name_of(hal::axis_at(axis.index));
        a.unit = c.unit;
        a.counts = axis.counts;
        a.position = static_cast<float>(axis.counts) * per_count;
        a.velocity = axis.estimator.velocity() * tick_hz_ * per_count;
        a.set_point = axis.limiter.set_point() * per_count;
        a.target = axis.limiter.target() * per_count;
        // From the latest reading, so a tripped axis shows how far it has drifted.
        const float error = axis.limiter.set_point() - static_cast<float>(axis.counts);
        a.following_error = error * per_count;
        a.drive_volts = axis.drive;
        a.dac_counts = axis.dac_counts;
        a.in_position = state_ == ServoState::kRunning && axis.limiter.at_target() &&
                        error <= axis.in_position && error >= -axis.in_position;
        done = done && a.in_position;
    }
    out.move_done = done;
    return out;
}

}  // namespace mitpar::firmware::servo

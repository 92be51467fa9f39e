// The servo's watchdog: it takes the learner's heartbeat and the force/IO board's
// overload notice, and the controller's own findings (following error, frozen encoder,
// HAL errors), and latches the first trip until an explicit reset. It decides; the
// controller acts (amplifiers off, DACs to 0 V) on the same tick.
#pragma once

#include <cstdint>

#include "firmware/servo/trip.hpp"
#include "hal/status.hpp"
#include "hal/time.hpp"

namespace mitpar::firmware::servo {

class SafetySupervisor {
  public:
    explicit SafetySupervisor(hal::Microseconds heartbeat_timeout)
        : heartbeat_timeout_(heartbeat_timeout) {}

    // Only a changed counter is a beat: a messaging layer re-delivering the latest
    // value of a stalled learner must not keep the servo alive.
    void note_heartbeat(std::uint32_t counter, hal::Microseconds now) {
        if (!heard_ || counter != last_counter_) {
            heard_ = true;
            last_counter_ = counter;
            last_beat_ = now;
        }
    }

    void note_overload() { overload_ = true; }

    // Starts the heartbeat clock (a full timeout of grace) when the amplifiers go on.
    void arm(hal::Microseconds now) {
        armed_ = true;
        last_beat_ = now;
    }
    void disarm() { armed_ = false; }

    // The checks of the board's own inputs, once per tick.
    void check(hal::Microseconds now, std::uint32_t tick) {
        if (overload_) {
            trip(TripCause::kForceOverload, kNoAxis, hal::Status::kOk, tick);
        }
        // A beat stamped ahead of the tick's clock counts from this tick, so a bad
        // stamp cannot hold the watchdog off for longer than one timeout.
        if (last_beat_ > now) {
            last_beat_ = now;
        }
        if (armed_ && now - last_beat_ >= heartbeat_timeout_) {
            trip(TripCause::kHeartbeatLost, kNoAxis, hal::Status::kOk, tick);
        }
    }

    void trip(TripCause cause, std::uint8_t axis, hal::Status status, std::uint32_t tick) {
        if (trip_.cause == TripCause::kNone) {
            trip_ = Trip{cause, axis, status, tick};
            armed_ = false;
        }
    }

    // Clears the latch and the overload notice; the amplifiers stay off until the
    // controller is enabled again.
    void reset() {
        trip_ = Trip{};
        overload_ = false;
        armed_ = false;
    }

    bool tripped() const { return trip_.cause != TripCause::kNone; }
    const Trip& trip_record() const { return trip_; }
    hal::Microseconds heartbeat_age(hal::Microseconds now) const {
        return heard_ && now >= last_beat_ ? now - last_beat_ : 0;
    }

  private:
    hal::Microseconds heartbeat_timeout_;
    hal::Microseconds last_beat_ = 0;
    std::uint32_t last_counter_ = 0;
    bool heard_ = false;
    bool armed_ = false;
    bool overload_ = false;
    Trip trip_{};
};

}  // namespace mitpar::firmware::servo

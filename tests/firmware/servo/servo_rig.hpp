// The servo controller wired to fake devices and six plant axes, advanced in simulated
// time only: tick k happens at k * period. The encoders read the plants (unless an
// axis is frozen); the plants see a DAC's volts only while its amplifier is enabled.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "firmware/servo/servo_controller.hpp"
#include "tests/firmware/servo/axis_plant.hpp"
#include "tests/firmware/servo/fake_servo_hal.hpp"

namespace mitpar::firmware::servo::testing {

// The rig's wiring: X and Y on the two-channel DAC board so both boards are used, the
// others on the eight-channel one at their own index; encoder channel i and enable line
// i for axis i.
template <class Encoders, class Dac>
AxisDrives<Encoders, Dac> rig_wiring(Encoders& encoders, Dac& two_channel, Dac& eight_channel) {
    AxisDrives<Encoders, Dac> axes{};
    for (unsigned i = 0; i < kAxisCount; ++i) {
        const bool on_two = i < 2;
        axes[i] = {&encoders, i, on_two ? &two_channel : &eight_channel, i,
                   static_cast<std::uint16_t>(1u << i)};
    }
    return axes;
}

// ~80 units/s^2 per volt and 5/s of viscous drag: what the default gains are for.
inline constexpr float kPlantAccelPerVolt = 80.0f;
inline constexpr float kPlantViscousPerS = 5.0f;

class ServoRig {
  public:
    explicit ServoRig(const ServoConfig& config = default_servo_config())
        : config_(config),
          wiring_(rig_wiring<hal::EncoderBank, hal::AnalogOutput>(encoders_, dt1401_, dt1406_)),
          controller_(config, HalServoDevices{dio_, wiring_}),
          plants_{make_plant(0), make_plant(1), make_plant(2),
                  make_plant(3), make_plant(4), make_plant(5)} {
        publish_encoders();
    }

    ServoController& controller() { return controller_; }
    const ServoConfig& config() const { return config_; }

    // Runs the next tick (writes are stamped with its number), then lets the plants
    // move for one period under the drives just written.
    void tick() {
        stamp_ = controller_.tick_count() + 1;
        if (heartbeat_every_ != 0 && stamp_ % heartbeat_every_ == 0) {
            heartbeat_counter_ += freeze_heartbeat_ ? 0 : 1;
            controller_.note_heartbeat(heartbeat_counter_, now(stamp_));
        }
        controller_.tick(now(stamp_));
        const double dt = static_cast<double>(config_.tick_period_us) * 1e-6;
        for (unsigned i = 0; i < kAxisCount; ++i) {
            plants_[i].step(applied_volts(i), dt);
        }
        publish_encoders();
    }
    void run(unsigned ticks) {
        for (unsigned i = 0; i < ticks; ++i) {
            tick();
        }
    }

    hal::Microseconds now(std::uint32_t tick) const { return tick * config_.tick_period_us; }
    hal::Microseconds now() const { return now(controller_.tick_count()); }

    // Beats (a fresh counter value) before every n-th tick; 0 stops the learner.
    void beat_every(unsigned n) { heartbeat_every_ = n; }
    // Keeps delivering the last counter value, as a messaging layer re-delivering the
    // latest sample of a stalled learner would.
    void freeze_heartbeat_counter() { freeze_heartbeat_ = true; }

    hal::Status enable() {
        stamp_ = controller_.tick_count();
        return controller_.enable(now());
    }

    // The encoder of `axis` keeps its current reading from now on.
    void freeze_encoder(unsigned axis) { frozen_[axis] = true; }
    // The encoder of `axis` reads `counts` from now on, whatever its plant does (a
    // counter that jumped).
    void force_encoder(unsigned axis, std::int32_t counts) {
        frozen_[axis] = true;
        encoders_.preset(wiring_[axis].encoder_channel, counts);
    }
    void fault_encoder(unsigned axis, hal::Status status) {
        encoders_.fault[wiring_[axis].encoder_channel] = status;
    }

    FakeDac& dac_of(unsigned axis) { return wiring_[axis].dac == &dt1401_ ? dt1401_ : dt1406_; }
    bool on_eight_channel_dac(unsigned axis) const { return wiring_[axis].dac == &dt1406_; }
    unsigned dac_channel(unsigned axis) const { return wiring_[axis].dac_channel; }
    const AxisPlant& plant(unsigned axis) const { return plants_[axis]; }
    bool amplifier_on(unsigned axis) const {
        return (dio_.outputs & wiring_[axis].amplifier_enable) != 0;
    }
    std::uint16_t enable_mask() const {
        std::uint16_t mask = 0;
        for (const AxisDrive<hal::EncoderBank, hal::AnalogOutput>& a : wiring_) {
            mask = static_cast<std::uint16_t>(mask | a.amplifier_enable);
        }
        return mask;
    }

    // The first tick, after the amplifiers were first enabled, on which the DIO was
    // told to turn every one of them off.
    std::optional<std::uint32_t> first_amplifiers_off_tick() const {
        const std::uint16_t mask = enable_mask();
        bool enabled = false;
        for (const DioWrite& w : dio_.log) {
            if ((w.mask & mask) != mask) {
                continue;
            }
            if ((w.value & mask) == mask) {
                enabled = true;
            } else if (enabled && (w.value & mask) == 0) {
                return w.tick;
            }
        }
        return std::nullopt;
    }
    // Whether this axis's DAC was written 0 on `tick`.
    bool dac_zeroed_on(unsigned axis, std::uint32_t tick) {
        for (const DacWrite& w : dac_of(axis).log) {
            if (w.tick == tick && w.channel == dac_channel(axis) && w.counts == 0) {
                return true;
            }
        }
        return false;
    }
    // Whether this axis's DAC was written anything but 0 on or after `tick`.
    bool dac_driven_since(unsigned axis, std::uint32_t tick) {
        for (const DacWrite& w : dac_of(axis).log) {
            if (w.tick >= tick && w.channel == dac_channel(axis) && w.counts != 0) {
                return true;
            }
        }
        return false;
    }
    void set_plant(unsigned axis, const AxisPlant& plant) {
        plants_[axis] = plant;
        publish_encoders();
    }

    FakeDigitalIo& dio() { return dio_; }
    FakeDac& dt1401() { return dt1401_; }
    FakeDac& dt1406() { return dt1406_; }

  private:
    AxisPlant make_plant(unsigned axis) const {
        return AxisPlant(kPlantAccelPerVolt, kPlantViscousPerS, config_.axes[axis].counts_per_unit);
    }
    float applied_volts(unsigned axis) {
        return amplifier_on(axis) ? FakeDac::volts(dac_of(axis).last[dac_channel(axis)]) : 0.0f;
    }
    void publish_encoders() {
        for (unsigned i = 0; i < kAxisCount; ++i) {
            if (!frozen_[i]) {
                encoders_.preset(wiring_[i].encoder_channel, plants_[i].counts());
            }
        }
    }

    std::uint32_t stamp_ = 0;
    FakeDac dt1401_{2, stamp_};
    FakeDac dt1406_{8, stamp_};
    FakeDigitalIo dio_{stamp_};
    ServoConfig config_;
    FakeEncoderBank encoders_{10};
    HalAxisDrives wiring_;
    ServoController controller_;
    std::array<AxisPlant, kAxisCount> plants_;
    std::array<bool, kAxisCount> frozen_{};
    unsigned heartbeat_every_ = 5;
    std::uint32_t heartbeat_counter_ = 0;
    bool freeze_heartbeat_ = false;
};

}  // namespace mitpar::firmware::servo::testing

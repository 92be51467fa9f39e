// Small images for the engine's tests and benchmark, written against the platform
// bundles as the real images will be.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "hal/platform.hpp"
#include "host_sim/engine/jr3_words.hpp"

namespace mitpar::engine::test {

// Servo-like: on each tick reads the six encoders and runs a PD loop per axis towards
// its target (DAC counts from encoder counts), amplifiers enabled at start.
class DummyServo {
  public:
    explicit DummyServo(hal::ServoPlatform& p, hal::Microseconds period = 1000)
        : p_(p), period_(period) {}

    hal::Status start() { return p_.amplifier_io.write_outputs(0x3F, enable_mask_); }
    hal::Microseconds tick_period() const { return period_; }

    void on_tick() {
        ++ticks_;
        last_tick_us_ = p_.clock.now();
        if (tick_times_.size() < tick_times_.capacity()) {
            tick_times_.push_back(last_tick_us_);
        }
        for (unsigned a = 0; a < hal::kAxisCount; ++a) {
            const hal::AxisIo& w = p_.axes[a];
            std::int32_t counts = 0;
            if (w.encoder->read(w.encoder_channel, counts) != hal::Status::kOk) {
                ++errors_;
                continue;
            }
            const std::int32_t velocity = counts - counts_[a];
            counts_[a] = counts;
            if (!driving_[a]) {
                continue;
            }
            const double command = kp_ * (target_[a] - counts) - kd_ * velocity;
            const double clipped = command > 2047 ? 2047 : (command < -2048 ? -2048 : command);
            if (w.dac->write(w.dac_channel, static_cast<std::int16_t>(clipped)) !=
                hal::Status::kOk) {
                ++errors_;
            }
        }
    }
    void on_doorbell() { ++doorbells_; }
    void run_background_once() { ++passes_; }
    std::uint64_t progress() const { return ticks_ + passes_; }

    void drive(unsigned axis, std::int32_t target) {
        driving_[axis] = true;
        target_[axis] = target;
    }
    void set_enables(std::uint16_t mask) { enable_mask_ = mask; }
    void keep_tick_times(std::size_t n) { tick_times_.reserve(n); }

    std::int32_t counts(unsigned axis) const { return counts_[axis]; }
    std::uint64_t ticks() const { return ticks_; }
    std::uint64_t errors() const { return errors_; }
    const std::vector<hal::Microseconds>& tick_times() const { return tick_times_; }

  private:
    hal::ServoPlatform& p_;
    hal::Microseconds period_;
    double kp_ = 2.0;   // DAC counts per encoder count
    double kd_ = 20.0;  // DAC counts per encoder count per tick
    std::uint16_t enable_mask_ = 0x3F;
    std::array<bool, hal::kAxisCount> driving_{};
    std::array<std::int32_t, hal::kAxisCount> target_{};
    std::array<std::int32_t, hal::kAxisCount> counts_{};
    std::uint64_t ticks_ = 0;
    std::uint64_t passes_ = 0;
    std::uint64_t doorbells_ = 0;
    std::uint64_t errors_ = 0;
    hal::Microseconds last_tick_us_ = 0;
    std::vector<hal::Microseconds> tick_times_;
};

// Force/IO-like: takes every JR3 word in the port interrupt and assembles samples.
class DummyForceIo {
  public:
    explicit DummyForceIo(hal::ForceIoPlatform& p) : p_(p) {}

    hal::Status start() { return p_.jr3_port.on_word(&DummyForceIo::on_word, this); }
    hal::Microseconds tick_period() const { return 1000; }
    void on_tick() { ++ticks_; }
    void on_doorbell() {}
    void run_background_once() { ++passes_; }
    std::uint64_t progress() const { return ticks_ + passes_; }

    std::uint64_t words() const { return words_; }
    std::uint64_t samples() const { return samples_; }
    std::uint64_t bad_samples() const { return bad_samples_; }
    const Jr3Sample& last_sample() const { return last_; }
    std::uint64_t sample_digest() const { return digest_; }

  private:
    static void on_word(void* self) { static_cast<DummyForceIo*>(self)->take_words(); }
    void take_words() {
        std::uint16_t word = 0;
        while (p_.jr3_port.read_word(word) == hal::Status::kOk) {
            ++words_;
            if (jr3_is_first_word(word)) {
                at_ = 0;
            }
            if (at_ < buffer_.size()) {
                buffer_[at_++] = word;
            }
            if (at_ == buffer_.size()) {
                at_ = buffer_.size() + 1;  // wait for the next first word
                if (jr3_parse_sample(buffer_, last_)) {
                    ++samples_;
                    for (const std::int16_t c : last_.counts) {
                        digest_ = (digest_ ^ static_cast<std::uint16_t>(c)) * 0x100000001B3ULL;
                    }
                } else {
                    ++bad_samples_;
                }
            }
        }
    }

    hal::ForceIoPlatform& p_;
    Jr3SampleWords buffer_{};
    std::size_t at_ = 0;
    Jr3Sample last_{};
    std::uint64_t words_ = 0;
    std::uint64_t samples_ = 0;
    std::uint64_t bad_samples_ = 0;
    std::uint64_t ticks_ = 0;
    std::uint64_t passes_ = 0;
    std::uint64_t digest_ = 0xCBF29CE484222325ULL;
};

// An image whose behaviour a test scripts with callbacks (test-only: heap and
// std::function are fine here).
class ScriptedImage {
  public:
    explicit ScriptedImage(hal::ProcessorPlatform& p, hal::Microseconds period = 0)
        : p_(p), period_(period) {}

    std::function<hal::Status(hal::ProcessorPlatform&)> on_start;
    std::function<void(hal::ProcessorPlatform&, std::uint64_t pass)> on_background;
    std::function<void(hal::ProcessorPlatform&)> doorbell;
    std::function<void(hal::ProcessorPlatform&)> tick;
    bool frozen = false;  // stops reporting progress (a hung main loop)

    hal::Status start() { return on_start ? on_start(p_) : hal::Status::kOk; }
    hal::Microseconds tick_period() const { return period_; }
    void on_tick() {
        ++ticks_;
        if (tick) {
            tick(p_);
        }
    }
    void on_doorbell() {
        ++doorbells_;
        doorbell_times_.push_back(p_.clock.now());
        if (doorbell) {
            doorbell(p_);
        }
    }
    void run_background_once() {
        if (on_background) {
            on_background(p_, passes_);
        }
        ++passes_;
    }
    std::uint64_t progress() const { return frozen ? 0 : ticks_ + passes_ + doorbells_; }

    std::uint64_t ticks() const { return ticks_; }
    std::uint64_t passes() const { return passes_; }
    std::uint64_t doorbells() const { return doorbells_; }
    const std::vector<hal::Microseconds>& doorbell_times() const { return doorbell_times_; }

  private:
    hal::ProcessorPlatform& p_;
    hal::Microseconds period_;
    std::uint64_t ticks_ = 0;
    std::uint64_t passes_ = 0;
    std::uint64_t doorbells_ = 0;
    std::vector<hal::Microseconds> doorbell_times_;
};

}  // namespace mitpar::engine::test

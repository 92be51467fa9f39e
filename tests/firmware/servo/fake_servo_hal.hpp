// Test doubles of the HAL devices the servo uses. Every write is recorded with the
// tick number the test is on (a stamp the test advances), so tests can assert on
// which tick the amplifiers went off. `final`, so the benchmark can devirtualise.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "hal/analog.hpp"
#include "hal/digital_io.hpp"
#include "hal/encoder.hpp"

namespace mitpar::firmware::servo::testing {

inline constexpr unsigned kMaxChannels = 16;

class FakeEncoderBank final : public hal::EncoderBank {
  public:
    explicit FakeEncoderBank(unsigned channels) : channels_(channels) {}

    hal::Status read(unsigned channel, std::int32_t& counts) override {
        if (channel >= channels_) {
            return hal::Status::kInvalidArgument;
        }
        if (fault[channel] != hal::Status::kOk) {
            return fault[channel];
        }
        counts = counts_[channel];
        return hal::Status::kOk;
    }
    hal::Status preset(unsigned channel, std::int32_t value) override {
        if (channel >= channels_) {
            return hal::Status::kInvalidArgument;
        }
        counts_[channel] = value;
        return hal::Status::kOk;
    }
    unsigned channel_count() const override { return channels_; }

    // What a read returns, unless that channel is faulted.
    std::array<hal::Status, kMaxChannels> fault{};

  private:
    unsigned channels_;
    std::array<std::int32_t, kMaxChannels> counts_{};
};

struct DacWrite {
    std::uint32_t tick;
    unsigned channel;
    std::int16_t counts;
};

// A +-10 V, 12-bit DAC board (the DT1401's two channels, the DT1406's eight).
class FakeDac final : public hal::AnalogOutput {
  public:
    FakeDac(unsigned channels, const std::uint32_t& stamp) : channels_(channels), stamp_(stamp) {}

    hal::Status write(unsigned channel, std::int16_t counts) override {
        if (channel >= channels_) {
            return hal::Status::kInvalidArgument;
        }
        if (fault != hal::Status::kOk) {
            return fault;
        }
        if (record) {
            log.push_back({stamp_, channel, counts});
        }
        last[channel] = counts;
        return hal::Status::kOk;
    }
    unsigned channel_count() const override { return channels_; }
    hal::AnalogRange range() const override { return {-10.0f, 10.0f, 12}; }

    static float volts(std::int16_t counts) { return static_cast<float>(counts) * 20.0f / 4096.0f; }

    std::array<std::int16_t, kMaxChannels> last{};
    std::vector<DacWrite> log;
    bool record = true;
    hal::Status fault = hal::Status::kOk;

  private:
    unsigned channels_;
    const std::uint32_t& stamp_;
};

struct DioWrite {
    std::uint32_t tick;
    std::uint16_t mask;
    std::uint16_t value;
};

class FakeDigitalIo final : public hal::DigitalIo {
  public:
    explicit FakeDigitalIo(const std::uint32_t& stamp) : stamp_(stamp) {}

    hal::Status write_outputs(std::uint16_t mask, std::uint16_t value) override {
        if (fault != hal::Status::kOk) {
            return fault;
        }
        if (record) {
            log.push_back({stamp_, mask, value});
        }
        outputs = static_cast<std::uint16_t>((outputs & ~mask) | (value & mask));
        return hal::Status::kOk;
    }
    hal::Status read_inputs(std::uint16_t& value) override {
        value = 0;
        return hal::Status::kOk;
    }

    std::uint16_t outputs = 0;
    std::vector<DioWrite> log;
    bool record = true;
    hal::Status fault = hal::Status::kOk;

  private:
    const std::uint32_t& stamp_;
};

}  // namespace mitpar::firmware::servo::testing

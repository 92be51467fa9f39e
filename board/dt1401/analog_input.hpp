// The DT1401 ADC as a hal::AnalogInput: write channel/gain (starts the conversion),
// poll the status until DONE (bounded), check ERROR, read the data.
#pragma once

#include <cstdint>

#include "board/common/bus.hpp"
#include "board/dt1401/board_table.hpp"
#include "hal/analog.hpp"

namespace mitpar::board::dt1401 {

template <Bus B>
class Dt1401AnalogInput final : public hal::AnalogInput {
  public:
    explicit Dt1401AnalogInput(B& bus, const Config& config) : bus_(bus), config_(config) {}

    // Software-start mode, no interrupt, any stale error cleared.
    hal::Status init() {
        bus_.write16(config_.base + reg::kAdcStatus, kControlClearError);
        return bus_status(bus_);
    }

    hal::Status read(unsigned channel, unsigned gain, std::int16_t& counts) override {
        std::uint16_t gain_code = 0;
        if (channel >= kAdcChannels || !find_gain_code(gain, gain_code)) {
            return hal::Status::kInvalidArgument;
        }
        bus_.write16(config_.base + reg::kAdcChannelGain,
                     static_cast<std::uint16_t>(gain_code << kGainShift | channel));
        if (bus_.take_bus_error()) {
            return hal::Status::kBusError;
        }
        std::uint16_t status = 0;
        const hal::Status waited = wait_done(status);
        if (waited != hal::Status::kOk) {
            return waited;
        }
        if ((status & kStatusError) != 0) {
            bus_.write16(config_.base + reg::kAdcStatus, kControlClearError);
            return hal::Status::kCorrupt;
        }
        const std::uint16_t raw = bus_.read16(config_.base + reg::kAdcData);
        if (bus_.take_bus_error()) {
            return hal::Status::kBusError;
        }
        counts = to_signed12(raw, kCoding);
        return hal::Status::kOk;
    }

    unsigned channel_count() const override { return kAdcChannels; }
    hal::AnalogRange range() const override { return {kMinVolts, kMaxVolts, kBits}; }

  private:
    static bool find_gain_code(unsigned gain, std::uint16_t& code) {
        for (std::uint16_t c = 0; c < sizeof kGains / sizeof kGains[0]; ++c) {
            if (kGains[c] == gain) {
                code = c;
                return true;
            }
        }
        return false;
    }

    hal::Status wait_done(std::uint16_t& status) {
        for (std::uint32_t poll = 0; poll < config_.conversion_poll_limit; ++poll) {
            status = bus_.read16(config_.base + reg::kAdcStatus);
            if (bus_.take_bus_error()) {
                return hal::Status::kBusError;
            }
            if ((status & kStatusDone) != 0) {
                return hal::Status::kOk;
            }
        }
        return hal::Status::kTimeout;
    }

    B& bus_;
    Config config_;
};

}  // namespace mitpar::board::dt1401

// The DT1406 as a hal::AnalogOutput: one word write per channel, no wait.
#pragma once

#include <cstdint>

#include "board/common/bus.hpp"
#include "board/common/word_dac.hpp"
#include "board/dt1406/board_table.hpp"
#include "hal/analog.hpp"

namespace mitpar::board::dt1406 {

template <Bus B>
class Dt1406AnalogOutput final : public hal::AnalogOutput {
  public:
    explicit Dt1406AnalogOutput(B& bus, const Config& config) : bus_(bus), config_(config) {}

    // Every channel to 0 V (the amplifiers' safe command).
    hal::Status init() {
        for (unsigned channel = 0; channel < kChannels; ++channel) {
            const hal::Status status = write(channel, 0);
            if (status != hal::Status::kOk) {
                return status;
            }
        }
        return hal::Status::kOk;
    }

    hal::Status write(unsigned channel, std::int16_t counts) override {
        return write_word_dac(bus_, config_.base, {reg::kDac0, kChannels, kCoding}, channel,
                              counts);
    }

    unsigned channel_count() const override { return kChannels; }
    hal::AnalogRange range() const override { return {kMinVolts, kMaxVolts, kBits}; }

  private:
    B& bus_;
    Config config_;
};

}  // namespace mitpar::board::dt1406

// The DT1401's two DACs as a hal::AnalogOutput: one word write per channel.
#pragma once

#include <cstdint>

#include "board/common/bus.hpp"
#include "board/common/word_dac.hpp"
#include "board/dt1401/board_table.hpp"
#include "hal/analog.hpp"

namespace mitpar::board::dt1401 {

template <Bus B>
class Dt1401AnalogOutput final : public hal::AnalogOutput {
  public:
    explicit Dt1401AnalogOutput(B& bus, const Config& config) : bus_(bus), config_(config) {}

    hal::Status write(unsigned channel, std::int16_t counts) override {
        return write_word_dac(bus_, config_.base, {reg::kDac0, kDacChannels, kCoding}, channel,
                              counts);
    }

    unsigned channel_count() const override { return kDacChannels; }
    hal::AnalogRange range() const override { return {kMinVolts, kMaxVolts, kBits}; }

  private:
    B& bus_;
    Config config_;
};

}  // namespace mitpar::board::dt1401

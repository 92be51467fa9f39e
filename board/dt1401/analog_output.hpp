// The DT1401's two DACs as a hal::AnalogOutput: one word write per channel.
#pragma once

#include <cstdint>

#include "board/common/bus.hpp"
#include "board/dt1401/board_table.hpp"
#include "hal/analog.hpp"

namespace mitpar::board::dt1401 {

template <Bus B>
class Dt1401AnalogOutput final : public hal::AnalogOutput {
  public:
    explicit Dt1401AnalogOutput(B& bus, const Config& config = kConfig)
        : bus_(bus), config_(config) {}

    hal::Status write(unsigned channel, std::int16_t counts) override {
        if (channel >= kDacChannels || !fits_signed12(counts)) {
            return hal::Status::kInvalidArgument;
        }
        bus_.write16(config_.base + reg::kDac0 + 2 * channel, from_signed12(counts, kCoding));
        return bus_status(bus_);
    }

    unsigned channel_count() const override { return kDacChannels; }
    hal::AnalogRange range() const override { return {kMinVolts, kMaxVolts, kBits}; }

  private:
    B& bus_;
    Config config_;
};

}  // namespace mitpar::board::dt1401

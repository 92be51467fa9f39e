// The DT1401's 16 digital lines as a hal::DigitalIo. The output latch is kept in a
// shadow so a masked write is one bus write, never a read-modify-write over VME.
#pragma once

#include <cstdint>

#include "board/common/bus.hpp"
#include "board/dt1401/board_table.hpp"
#include "hal/digital_io.hpp"

namespace mitpar::board::dt1401 {

template <Bus B>
class Dt1401DigitalIo final : public hal::DigitalIo {
  public:
    explicit Dt1401DigitalIo(B& bus, const Config& config) : bus_(bus), config_(config) {}

    // Outputs low first (amplifiers disabled), then the tabled lines become outputs.
    hal::Status init() {
        shadow_ = 0;
        bus_.write16(config_.base + reg::kDigitalOut, shadow_);
        bus_.write16(config_.base + reg::kDigitalDirection, config_.output_lines);
        return bus_status(bus_);
    }

    hal::Status write_outputs(std::uint16_t mask, std::uint16_t value) override {
        if ((mask & ~config_.output_lines) != 0) {
            return hal::Status::kInvalidArgument;
        }
        shadow_ = static_cast<std::uint16_t>((shadow_ & ~mask) | (value & mask));
        bus_.write16(config_.base + reg::kDigitalOut, shadow_);
        return bus_status(bus_);
    }

    hal::Status read_inputs(std::uint16_t& value) override {
        value = bus_.read16(config_.base + reg::kDigitalIn);
        return bus_status(bus_);
    }

  private:
    B& bus_;
    Config config_;
    std::uint16_t shadow_ = 0;
};

}  // namespace mitpar::board::dt1401

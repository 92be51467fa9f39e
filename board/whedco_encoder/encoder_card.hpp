// One Whedco dual-channel card as a hal::EncoderBank. A read latches the counter and
// takes the four latch bytes; a preset loads the preset register and transfers it.
#pragma once

#include <cstdint>

#include "board/common/bus.hpp"
#include "board/common/byte_registers.hpp"
#include "board/whedco_encoder/board_table.hpp"
#include "hal/encoder.hpp"

namespace mitpar::board::whedco {

template <Bus B>
class WhedcoEncoderCard final : public hal::EncoderBank {
  public:
    WhedcoEncoderCard(B& bus, const Config& config)
        : bus_(bus), config_(config), regs_(bus, config.base) {}

    // Per channel: master reset (counter 0), inputs on, the tabled quadrature mode.
    hal::Status init() {
        for (unsigned channel = 0; channel < kChannelsPerCard; ++channel) {
            control(channel, kSelectMcr | kMcrMasterReset);
            control(channel, kSelectIcr | kIcrEnableInputs);
            control(channel,
                    static_cast<std::uint8_t>(kSelectQr | (config_.quadrature_mode & kQrModeMask)));
        }
        return bus_status(bus_);
    }

    hal::Status read(unsigned channel, std::int32_t& counts) override {
        if (channel >= kChannelsPerCard) {
            return hal::Status::kInvalidArgument;
        }
        control(channel, kSelectMcr | kMcrResetPointer | kMcrLatchCounter);
        std::uint32_t value = 0;
        for (unsigned i = 0; i < kCounterBytes; ++i) {
            value |= std::uint32_t{regs_.get(register_of(channel, reg::kData))} << (8 * i);
        }
        if (bus_.take_bus_error()) {
            return hal::Status::kBusError;
        }
        counts = static_cast<std::int32_t>(value);
        return hal::Status::kOk;
    }

    hal::Status preset(unsigned channel, std::int32_t counts) override {
        if (channel >= kChannelsPerCard) {
            return hal::Status::kInvalidArgument;
        }
        control(channel, kSelectMcr | kMcrResetPointer);
        const auto value = static_cast<std::uint32_t>(counts);
        for (unsigned i = 0; i < kCounterBytes; ++i) {
            regs_.set(register_of(channel, reg::kData),
                      static_cast<std::uint8_t>(value >> (8 * i)));
        }
        control(channel, kSelectMcr | kMcrLoadPreset);
        return bus_status(bus_);
    }

    unsigned channel_count() const override { return kChannelsPerCard; }

  private:
    static unsigned register_of(unsigned channel, unsigned reg) {
        return channel * reg::kPerChannel + reg;
    }
    void control(unsigned channel, std::uint8_t value) {
        regs_.set(register_of(channel, reg::kControl), value);
    }

    B& bus_;
    Config config_;
    ByteRegisters<B, kLane> regs_;
};

}  // namespace mitpar::board::whedco

#include "host_sim/devices/dt1401_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "board/common/converter_coding.hpp"
#include "board/dt1401/board_table.hpp"

namespace mitpar::devices {

namespace dt = board::dt1401;

namespace {

constexpr double kSpan = dt::kMaxVolts - dt::kMinVolts;
constexpr double kCodes = 1 << dt::kBits;

std::uint16_t code_for(double volts) {
    const double counts = std::round(volts / kSpan * kCodes);
    const auto clipped = static_cast<std::int16_t>(
        std::clamp(counts, double{board::kCounts12Min}, double{board::kCounts12Max}));
    return board::from_signed12(clipped, dt::kCoding);
}

void check_channel(unsigned channel, unsigned count, const char* what) {
    if (channel >= count) {
        throw std::out_of_range(std::string("Dt1401Model: ") + what + " channel " +
                                std::to_string(channel) + " out of range");
    }
}

}  // namespace

Dt1401Model::Dt1401Model(std::uint64_t conversion_ticks) : conversion_ticks_(conversion_ticks) {}

void Dt1401Model::set_input_volts(unsigned channel, double volts) {
    check_channel(channel, dt::kAdcChannels, "ADC");
    inputs_[channel] = volts;
}

std::int16_t Dt1401Model::dac_counts(unsigned channel) const {
    check_channel(channel, dt::kDacChannels, "DAC");
    return board::to_signed12(dacs_[channel], dt::kCoding);
}

double Dt1401Model::dac_volts(unsigned channel) const {
    return dac_counts(channel) * kSpan / kCodes;
}

void Dt1401Model::advance(std::uint64_t ticks) {
    if ((status_ & dt::kStatusBusy) == 0 || stuck_) {
        return;
    }
    remaining_ -= std::min(ticks, remaining_);
    if (remaining_ == 0) {
        complete();
    }
}

void Dt1401Model::start(std::uint16_t channel_gain) {
    if ((status_ & dt::kStatusBusy) != 0) {
        status_ |= dt::kStatusError;
        return;
    }
    channel_gain_ = channel_gain;
    status_ = static_cast<std::uint16_t>((status_ & dt::kStatusError) | dt::kStatusBusy);
    remaining_ = conversion_ticks_;
    if (remaining_ == 0 && !stuck_) {
        complete();
    }
}

void Dt1401Model::complete() {
    const unsigned channel = channel_gain_ & dt::kChannelMask;
    const unsigned gain = dt::kGains[(channel_gain_ >> dt::kGainShift) & dt::kGainCodeMask];
    data_ = code_for(inputs_[channel] * gain);
    status_ = static_cast<std::uint16_t>((status_ & ~dt::kStatusBusy) | dt::kStatusDone);
    if (inject_error_) {
        status_ |= dt::kStatusError;
        inject_error_ = false;
    }
    ++conversions_;
}

std::uint16_t Dt1401Model::read_word(std::uint32_t offset) {
    switch (offset) {
        case dt::reg::kAdcStatus:
            return static_cast<std::uint16_t>(status_ | control_);
        case dt::reg::kAdcChannelGain:
            return channel_gain_;
        case dt::reg::kAdcData:
            status_ &= static_cast<std::uint16_t>(~dt::kStatusDone);
            return data_;
        case dt::reg::kDigitalOut:
            return output_latch_;
        case dt::reg::kDigitalIn:
            return static_cast<std::uint16_t>((output_latch_ & direction_) |
                                              (external_ & ~direction_));
        case dt::reg::kDigitalDirection:
            return direction_;
        default:
            if (offset >= dt::reg::kDac0 && offset < dt::reg::kDac0 + 2 * dt::kDacChannels) {
                return dacs_[(offset - dt::reg::kDac0) / 2];
            }
            return 0xFFFF;
    }
}

void Dt1401Model::write_word(std::uint32_t offset, std::uint16_t value) {
    switch (offset) {
        case dt::reg::kAdcStatus:
            if ((value & dt::kControlClearError) != 0) {
                status_ &= static_cast<std::uint16_t>(~dt::kStatusError);
            }
            control_ = value & (dt::kControlInterruptEnable | dt::kControlModeMask);
            break;
        case dt::reg::kAdcChannelGain:
            start(value);
            break;
        case dt::reg::kDigitalOut:
            output_latch_ = value;
            break;
        case dt::reg::kDigitalDirection:
            direction_ = value;
            break;
        default:
            if (offset >= dt::reg::kDac0 && offset < dt::reg::kDac0 + 2 * dt::kDacChannels) {
                dacs_[(offset - dt::reg::kDac0) / 2] = value & 0x0FFF;
            }
            break;
    }
}

}  // namespace mitpar::devices

#include "host_sim/devices/whedco_encoder_model.hpp"

#include <stdexcept>
#include <string>

#include "board/whedco_encoder/board_table.hpp"

namespace mitpar::devices {

namespace wh = board::whedco;
static_assert(wh::kChannelsPerCard == 2);

namespace {
std::int64_t floor_div(std::int64_t value, std::int64_t divisor) {
    const std::int64_t q = value / divisor;
    return (value % divisor != 0 && value < 0) ? q - 1 : q;
}
}  // namespace

template class ByteRegisterModel<WhedcoEncoderModel, wh::kLane>;

WhedcoEncoderModel::~WhedcoEncoderModel() = default;

WhedcoEncoderModel::WhedcoEncoderModel() = default;

unsigned WhedcoEncoderModel::checked(unsigned channel) const {
    if (channel >= channels_.size()) {
        throw std::out_of_range("WhedcoEncoderModel: channel " + std::to_string(channel) +
                                " out of range");
    }
    return channel;
}

std::int64_t WhedcoEncoderModel::decoded(const Channel& channel, std::int64_t edges) {
    switch (channel.quadrature & wh::kQrModeMask) {
        case wh::kQrX1:
            return floor_div(edges, 4);
        case wh::kQrX2:
            return floor_div(edges, 2);
        case wh::kQrX4:
            return edges;
        default:
            return 0;
    }
}

void WhedcoEncoderModel::set_position(unsigned channel_index, std::int64_t quadrature_edges) {
    Channel& channel = channels_[checked(channel_index)];
    if (channel.inputs_enabled) {
        const std::int64_t delta =
            decoded(channel, quadrature_edges) - decoded(channel, channel.edges);
        channel.counter += static_cast<std::uint32_t>(delta);  // 32-bit wrap, as the counter
    }
    channel.edges = quadrature_edges;
}

std::int32_t WhedcoEncoderModel::counter(unsigned channel) const {
    return static_cast<std::int32_t>(channels_[checked(channel)].counter);
}

std::uint8_t WhedcoEncoderModel::quadrature_mode(unsigned channel) const {
    return channels_[checked(channel)].quadrature;
}

std::uint8_t WhedcoEncoderModel::read_register(unsigned reg) {
    if (reg >= wh::reg::kPerChannel * channels_.size()) {
        return 0xFF;
    }
    Channel& channel = channels_[reg / wh::reg::kPerChannel];
    if (reg % wh::reg::kPerChannel != wh::reg::kData) {
        return 0xFF;  // control registers are write-only
    }
    const unsigned byte = channel.pointer;
    channel.pointer = (channel.pointer + 1) % wh::kCounterBytes;
    return static_cast<std::uint8_t>(channel.output_latch >> (8 * byte));
}

void WhedcoEncoderModel::write_register(unsigned reg, std::uint8_t value) {
    if (reg >= wh::reg::kPerChannel * channels_.size()) {
        return;
    }
    Channel& channel = channels_[reg / wh::reg::kPerChannel];
    if (reg % wh::reg::kPerChannel == wh::reg::kControl) {
        control(channel, value);
        return;
    }
    const unsigned shift = 8 * channel.pointer;
    channel.preset = (channel.preset & ~(0xFFU << shift)) | (std::uint32_t{value} << shift);
    channel.pointer = (channel.pointer + 1) % wh::kCounterBytes;
}

void WhedcoEncoderModel::control(Channel& channel, std::uint8_t value) {
    switch (value & wh::kSelectMask) {
        case wh::kSelectMcr:
            if ((value & wh::kMcrMasterReset) != 0) {
                const std::int64_t edges = channel.edges;
                channel = Channel{};
                channel.edges = edges;
            }
            if ((value & wh::kMcrResetPointer) != 0) {
                channel.pointer = 0;
            }
            if ((value & wh::kMcrResetCounter) != 0) {
                channel.counter = 0;
            }
            if ((value & wh::kMcrLoadPreset) != 0) {
                channel.counter = channel.preset;
            }
            if ((value & wh::kMcrLatchCounter) != 0) {
                channel.output_latch = channel.counter;
            }
            break;
        case wh::kSelectIcr:
            channel.inputs_enabled = (value & wh::kIcrEnableInputs) != 0;
            break;
        case wh::kSelectQr:
            channel.quadrature = value & wh::kQrModeMask;
            break;
        default:
            break;  // OCCR: output/compare control, not modelled
    }
}

}  // namespace mitpar::devices

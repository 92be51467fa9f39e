#include "host_sim/devices/dt1406_model.hpp"

#include <stdexcept>
#include <string>

#include "board/common/converter_coding.hpp"
#include "board/dt1406/board_table.hpp"

namespace mitpar::devices {

namespace dt = board::dt1406;
static_assert(dt::kChannels == 8);

namespace {
void check_channel(unsigned channel) {
    if (channel >= dt::kChannels) {
        throw std::out_of_range("Dt1406Model: channel " + std::to_string(channel) +
                                " out of range");
    }
}
}  // namespace

std::int16_t Dt1406Model::counts(unsigned channel) const {
    check_channel(channel);
    return board::to_signed12(codes_[channel], dt::kCoding);
}

double Dt1406Model::volts(unsigned channel) const {
    return counts(channel) * double{dt::kMaxVolts - dt::kMinVolts} / (1 << dt::kBits);
}

std::uint64_t Dt1406Model::writes(unsigned channel) const {
    check_channel(channel);
    return writes_[channel];
}

bool Dt1406Model::decode(std::uint32_t offset, unsigned& channel) const {
    if (offset < dt::reg::kDac0 || offset >= dt::reg::kDac0 + 2 * dt::kChannels) {
        return false;
    }
    channel = (offset - dt::reg::kDac0) / 2;
    return true;
}

std::uint16_t Dt1406Model::read_word(std::uint32_t offset) {
    unsigned channel = 0;
    return decode(offset, channel) ? codes_[channel] : 0xFFFF;
}

void Dt1406Model::write_word(std::uint32_t offset, std::uint16_t value) {
    unsigned channel = 0;
    if (decode(offset, channel)) {
        codes_[channel] = value & 0x0FFF;
        ++writes_[channel];
    }
}

}  // namespace mitpar::devices

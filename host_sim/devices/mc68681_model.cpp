#include "host_sim/devices/mc68681_model.hpp"

#include <algorithm>

#include "board/ironics_iv3201a/board_table.hpp"

namespace mitpar::devices {

namespace duart = board::iv3201a::duart;

template class ByteRegisterModel<Mc68681Model, duart::kLane>;

Mc68681Model::~Mc68681Model() = default;

Mc68681Model::Mc68681Model() = default;

void Mc68681Model::push_input(const std::string& text) {
    input_.insert(input_.end(), text.begin(), text.end());
}

std::uint8_t Mc68681Model::read_register(unsigned reg) {
    switch (reg) {
        case duart::reg::kStatusA:
            return static_cast<std::uint8_t>(
                (tx_ready_ ? duart::kStatusTxReady | duart::kStatusTxEmpty : 0) |
                (input_.empty() ? 0 : duart::kStatusRxReady));
        case duart::reg::kDataA: {
            if (input_.empty()) {
                return 0;
            }
            const char c = input_.front();
            input_.pop_front();
            return static_cast<std::uint8_t>(c);
        }
        case duart::reg::kModeA: {
            const std::uint8_t mode = mode_pointer_at_mr2_ ? mode2_ : mode1_;
            mode_pointer_at_mr2_ = true;
            return mode;
        }
        default:
            return 0;
    }
}

void Mc68681Model::write_register(unsigned reg, std::uint8_t value) {
    switch (reg) {
        case duart::reg::kModeA:
            (mode_pointer_at_mr2_ ? mode2_ : mode1_) = value;
            mode_pointer_at_mr2_ = true;
            break;
        case duart::reg::kStatusA:
            clock_select_ = value;
            break;
        case duart::reg::kCommandA:
            command(value);
            break;
        case duart::reg::kDataA:
            if (tx_enabled_) {
                transmitted_ += static_cast<char>(value);
            }
            break;
        case duart::reg::kAuxControl:
            aux_control_ = value;
            break;
        case duart::reg::kInterruptMask:
            interrupt_mask_ = value;
            break;
        default:
            break;
    }
}

void Mc68681Model::discard_transmitted(std::size_t count) {
    count = std::min(count, transmitted_.size());
    transmitted_.erase(0, count);
    discarded_ += count;
}

void Mc68681Model::command(std::uint8_t value) {
    // Bits 1-0 and 3-2: receiver and transmitter enable (01) / disable (10).
    const unsigned rx = value & 0x03;
    const unsigned tx = (value >> 2) & 0x03;
    if (rx == 1) {
        rx_enabled_ = true;
    } else if (rx == 2) {
        rx_enabled_ = false;
    }
    if (tx == 1) {
        tx_enabled_ = true;
    } else if (tx == 2) {
        tx_enabled_ = false;
    }
    switch (value & duart::kCommandMiscMask) {
        case duart::kCommandResetModePointer:
            mode_pointer_at_mr2_ = false;
            break;
        case duart::kCommandResetReceiver:
            rx_enabled_ = false;
            input_.clear();
            break;
        case duart::kCommandResetTransmitter:
            tx_enabled_ = false;
            break;
        default:
            break;
    }
}

}  // namespace mitpar::devices

#include "host_sim/devices/iv3273_model.hpp"

#include "board/ironics_iv3273/board_table.hpp"

namespace mitpar::devices {

namespace iv3273 = board::iv3273;

template class ByteRegisterModel<Iv3273Model, iv3273::kLane>;

Iv3273Model::~Iv3273Model() = default;

Iv3273Model::Iv3273Model() = default;

std::uint32_t Iv3273Model::timeout_period_us() const {
    return iv3273::kTimeoutPeriodUs[timer_control_ & iv3273::kTimerPeriodMask];
}

void Iv3273Model::on_bus_fault(const BusFault& fault) {
    if ((timer_control_ & iv3273::kTimerEnable) == 0) {
        return;  // on the real cage the CPU would hang; the model bus still flags it
    }
    ++timeouts_;
    if ((status_ & iv3273::kStatusTimedOut) != 0) {
        status_ |= iv3273::kStatusAnother;
        return;
    }
    status_ |= iv3273::kStatusTimedOut;
    address_ = fault.address;
    write_ = fault.write;
}

std::uint8_t Iv3273Model::read_register(unsigned reg) {
    if (reg >= iv3273::reg::kErrorAddress &&
        reg < iv3273::reg::kErrorAddress + iv3273::kErrorAddressBytes) {
        const unsigned shift =
            8 * (iv3273::kErrorAddressBytes - 1 - (reg - iv3273::reg::kErrorAddress));
        return static_cast<std::uint8_t>(address_ >> shift);
    }
    switch (reg) {
        case iv3273::reg::kTimerControl:
            return timer_control_;
        case iv3273::reg::kErrorStatus:
            return status_;
        case iv3273::reg::kErrorCycle:
            return write_ ? iv3273::kCycleWrite : 0;
        default:
            return 0xFF;
    }
}

void Iv3273Model::write_register(unsigned reg, std::uint8_t value) {
    switch (reg) {
        case iv3273::reg::kTimerControl:
            timer_control_ = value & (iv3273::kTimerEnable | iv3273::kTimerPeriodMask);
            break;
        case iv3273::reg::kErrorStatus:
            status_ &= static_cast<std::uint8_t>(~value);
            break;
        default:
            break;
    }
}

}  // namespace mitpar::devices

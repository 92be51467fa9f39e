#include "host_sim/devices/iv3201a_mailbox_model.hpp"

#include "board/ironics_iv3201a/board_table.hpp"

namespace mitpar::devices {

namespace mailbox = board::iv3201a::mailbox;

Iv3201aMailboxModel::Iv3201aMailboxModel() : local_(*this), vme_(*this) {
    static_assert(kEnableBit == mailbox::kControlEnable &&
                  kLevelMask == mailbox::kControlLevelMask);
}

void Iv3201aMailboxModel::ring() {
    rung_again_ = rung_again_ || pending_;
    pending_ = true;
    ++rings_;
    line_.drive(irq_asserted());
}

template class ByteRegisterModel<Iv3201aMailboxModel::Local, mailbox::kLane>;

Iv3201aMailboxModel::Local::~Local() = default;

Iv3201aMailboxModel::Local::Local(Iv3201aMailboxModel& owner) : owner_(owner) {}

std::uint8_t Iv3201aMailboxModel::Local::read_register(unsigned reg) {
    switch (reg) {
        case mailbox::reg::kControl:
            return owner_.control_;
        case mailbox::reg::kStatus:
            return static_cast<std::uint8_t>((owner_.pending_ ? mailbox::kStatusPending : 0) |
                                             (owner_.rung_again_ ? mailbox::kStatusRungAgain : 0));
        case mailbox::reg::kVector:
            return owner_.vector_;
        default:
            return 0xFF;
    }
}

void Iv3201aMailboxModel::Local::write_register(unsigned reg, std::uint8_t value) {
    switch (reg) {
        case mailbox::reg::kControl:
            owner_.control_ = value & (mailbox::kControlEnable | mailbox::kControlLevelMask);
            break;
        case mailbox::reg::kStatus:
            if ((value & mailbox::kStatusPending) != 0) {
                owner_.pending_ = false;
            }
            if ((value & mailbox::kStatusRungAgain) != 0) {
                owner_.rung_again_ = false;
            }
            break;
        case mailbox::reg::kVector:
            owner_.vector_ = value;
            break;
        default:
            break;
    }
    owner_.line_.drive(owner_.irq_asserted());
}

std::uint32_t Iv3201aMailboxModel::Vme::read(std::uint32_t, AccessSize) {
    return 0xFFFFFFFF;  // write-only location: reads do not ring
}

void Iv3201aMailboxModel::Vme::write(std::uint32_t, AccessSize, std::uint32_t) {
    owner_.ring();
}

}  // namespace mitpar::devices

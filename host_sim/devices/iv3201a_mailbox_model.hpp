// The IV-3201A location-monitor mailbox (board_table.hpp, modelled on the MVME136/147):
// two faces of one latch. vme() is the A16 slave: any write there rings. local() is
// the board's own register block: control (enable, level), status (W1C), vector.
#pragma once

#include <cstdint>

#include "board/ironics_iv3201a/board_table.hpp"
#include "host_sim/devices/byte_register_model.hpp"
#include "host_sim/devices/irq_line.hpp"

namespace mitpar::devices {

class Iv3201aMailboxModel {
  public:
    Iv3201aMailboxModel();

    DeviceModel& local() { return local_; }
    DeviceModel& vme() { return vme_; }

    // The board's interrupt request: a doorbell pending and enabled; also as a line.
    bool irq_asserted() const { return pending_ & ((control_ & kEnableBit) != 0); }
    void connect_irq(std::uint32_t& requests, unsigned bit) {
        line_.connect(requests, bit);
        line_.drive(irq_asserted());
    }
    unsigned irq_level() const { return control_ & kLevelMask; }
    std::uint8_t vector() const { return vector_; }
    bool pending() const { return pending_; }
    std::uint64_t ring_count() const { return rings_; }

  private:
    static constexpr std::uint8_t kEnableBit = 0x80;
    static constexpr std::uint8_t kLevelMask = 0x07;

    class Local final : public ByteRegisterModel<Local, board::iv3201a::mailbox::kLane> {
      public:
        explicit Local(Iv3201aMailboxModel& owner);
        ~Local() override;  // the key function: the vtable lives in the devices library

      private:
        friend ByteRegisterModel;
        std::uint8_t read_register(unsigned reg);
        void write_register(unsigned reg, std::uint8_t value);

        Iv3201aMailboxModel& owner_;
    };

    class Vme final : public DeviceModel {
      public:
        explicit Vme(Iv3201aMailboxModel& owner) : owner_(owner) {}
        std::uint32_t read(std::uint32_t offset, AccessSize size) override;
        void write(std::uint32_t offset, AccessSize size, std::uint32_t value) override;

      private:
        Iv3201aMailboxModel& owner_;
    };

    void ring();

    Local local_;
    Vme vme_;
    bool pending_ = false;
    bool rung_again_ = false;
    std::uint8_t control_ = 0;
    std::uint8_t vector_ = 0x0F;  // uninitialised-interrupt vector until set
    std::uint64_t rings_ = 0;
    IrqLine line_;
};

extern template class ByteRegisterModel<Iv3201aMailboxModel::Local, board::iv3201a::mailbox::kLane>;

}  // namespace mitpar::devices

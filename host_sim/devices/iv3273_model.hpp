// The IV-3273 VMEbus timer and bus-error status (board_table.hpp): listens to the
// model bus for cycles nobody answered and, when its timer is enabled, latches the
// first one's address and direction until the CPU clears the status.
#pragma once

#include <cstdint>

#include "board/ironics_iv3273/board_table.hpp"
#include "host_sim/devices/byte_register_model.hpp"
#include "host_sim/devices/model_bus.hpp"

namespace mitpar::devices {

class Iv3273Model final : public ByteRegisterModel<Iv3273Model, board::iv3273::kLane>,
                          public BusFaultListener {
  public:
    Iv3273Model();
    ~Iv3273Model() override;  // the key function: the vtable lives in the devices library

    void on_bus_fault(const BusFault& fault) override;

    bool timer_enabled() const { return (timer_control_ & 0x80) != 0; }
    std::uint32_t timeout_period_us() const;
    std::uint64_t timeout_count() const { return timeouts_; }

  private:
    friend ByteRegisterModel;
    std::uint8_t read_register(unsigned reg);
    void write_register(unsigned reg, std::uint8_t value);

    std::uint8_t timer_control_ = 0;
    std::uint8_t status_ = 0;
    std::uint32_t address_ = 0;
    bool write_ = false;
    std::uint64_t timeouts_ = 0;
};

extern template class ByteRegisterModel<Iv3273Model, board::iv3273::kLane>;

}  // namespace mitpar::devices

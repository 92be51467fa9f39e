// MC68681 DUART, channel A only, as far as a polled console uses it: mode registers
// behind the MR pointer, the clock select, commands, a transmitter that is ready (unless
// a test holds it busy) and records what it sends, a receiver fed from a queue.
#pragma once

#include <cstdint>
#include <deque>
#include <string>

#include "board/ironics_iv3201a/board_table.hpp"
#include "host_sim/devices/byte_register_model.hpp"

namespace mitpar::devices {

class Mc68681Model final : public ByteRegisterModel<Mc68681Model, board::iv3201a::duart::kLane> {
  public:
    Mc68681Model();
    ~Mc68681Model() override;  // the key function: the vtable lives in the devices library

    void push_input(const std::string& text);
    // A transmitter held not ready takes nothing (a test's stand-in for a slow line).
    void set_transmitter_ready(bool ready) { tx_ready_ = ready; }
    // What the channel sent and nobody took yet (discard_transmitted), in order.
    const std::string& transmitted() const { return transmitted_; }
    // Drops the first `count` characters of transmitted() (all of it if fewer): whoever
    // reads the console has them elsewhere. A long series keeps only what it still reads.
    void discard_transmitted(std::size_t count);
    // Characters sent and discarded since the model was made.
    std::size_t discarded() const { return discarded_; }
    std::uint8_t mode1() const { return mode1_; }
    std::uint8_t mode2() const { return mode2_; }
    std::uint8_t clock_select() const { return clock_select_; }
    std::uint8_t aux_control() const { return aux_control_; }
    std::uint8_t interrupt_mask() const { return interrupt_mask_; }
    bool receiver_enabled() const { return rx_enabled_; }
    bool transmitter_enabled() const { return tx_enabled_; }

  private:
    friend ByteRegisterModel;
    std::uint8_t read_register(unsigned reg);
    void write_register(unsigned reg, std::uint8_t value);

    void command(std::uint8_t value);

    std::deque<char> input_;
    std::string transmitted_;
    std::size_t discarded_ = 0;
    bool mode_pointer_at_mr2_ = false;
    std::uint8_t mode1_ = 0;
    std::uint8_t mode2_ = 0;
    std::uint8_t clock_select_ = 0;
    std::uint8_t aux_control_ = 0;
    std::uint8_t interrupt_mask_ = 0;
    bool rx_enabled_ = false;
    bool tx_enabled_ = false;
    bool tx_ready_ = true;
};

extern template class ByteRegisterModel<Mc68681Model, board::iv3201a::duart::kLane>;

}  // namespace mitpar::devices

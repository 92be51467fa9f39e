// A Whedco dual-channel card (board/whedco_encoder/board_table.hpp): per channel a
// 32-bit counter driven by the plant through set_position (the encoder's absolute
// position in quadrature edges), decoded x1/x2/x4 by the quadrature register, with
// preset and output latches behind a byte pointer, LS7166 style.
#pragma once

#include <array>
#include <cstdint>

#include "board/whedco_encoder/board_table.hpp"
#include "host_sim/devices/byte_register_model.hpp"

namespace mitpar::devices {

class WhedcoEncoderModel final
    : public ByteRegisterModel<WhedcoEncoderModel, board::whedco::kLane> {
  public:
    WhedcoEncoderModel();
    ~WhedcoEncoderModel() override;  // the key function: the vtable lives in the devices library

    // Moves the encoder; the counter follows by the decoded number of counts.
    void set_position(unsigned channel, std::int64_t quadrature_edges);
    std::int32_t counter(unsigned channel) const;
    std::uint8_t quadrature_mode(unsigned channel) const;

  private:
    friend ByteRegisterModel;
    std::uint8_t read_register(unsigned reg);
    void write_register(unsigned reg, std::uint8_t value);

    struct Channel {
        std::int64_t edges = 0;
        std::uint32_t counter = 0;
        std::uint32_t preset = 0;
        std::uint32_t output_latch = 0;
        unsigned pointer = 0;
        std::uint8_t quadrature = 0;
        bool inputs_enabled = false;
    };

    static std::int64_t decoded(const Channel& channel, std::int64_t edges);
    void control(Channel& channel, std::uint8_t value);
    unsigned checked(unsigned channel) const;

    std::array<Channel, 2> channels_{};
};

extern template class ByteRegisterModel<WhedcoEncoderModel, board::whedco::kLane>;

}  // namespace mitpar::devices

// The DT1406 (board/dt1406/board_table.hpp): eight DAC data registers whose outputs
// the plant reads as counts or volts.
#pragma once

#include <array>
#include <cstdint>

#include "host_sim/devices/word_register_model.hpp"

namespace mitpar::devices {

class Dt1406Model final : public WordRegisterModel {
  public:
    std::int16_t counts(unsigned channel) const;
    double volts(unsigned channel) const;
    std::uint64_t writes(unsigned channel) const;

  protected:
    std::uint16_t read_word(std::uint32_t offset) override;
    void write_word(std::uint32_t offset, std::uint16_t value) override;

  private:
    bool decode(std::uint32_t offset, unsigned& channel) const;

    std::array<std::uint16_t, 8> codes_{};
    std::array<std::uint64_t, 8> writes_{};
};

}  // namespace mitpar::devices

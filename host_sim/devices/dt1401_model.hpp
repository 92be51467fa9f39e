// The DT1401 (board/dt1401/board_table.hpp): a conversion started by a channel/gain
// write takes a set number of model ticks, then sets DONE with the 12-bit code of the
// input voltage times the gain; reading the data clears DONE. Starting while BUSY is
// an overrun (ERROR). Faults to inject: a converter that never finishes, an error.
// Two DACs and 16 digital lines (direction register, output latch, external levels).
#pragma once

#include <array>
#include <cstdint>

#include "host_sim/devices/word_register_model.hpp"

namespace mitpar::devices {

class Dt1401Model final : public WordRegisterModel {
  public:
    explicit Dt1401Model(std::uint64_t conversion_ticks = 25);

    void set_input_volts(unsigned channel, double volts);
    void set_stuck(bool stuck) { stuck_ = stuck; }
    void inject_error() { inject_error_ = true; }
    void set_external_lines(std::uint16_t levels) { external_ = levels; }

    std::int16_t dac_counts(unsigned channel) const;
    double dac_volts(unsigned channel) const;
    // What the output lines drive (latch bits of lines set as outputs).
    std::uint16_t driven_lines() const { return output_latch_ & direction_; }
    std::uint16_t direction() const { return direction_; }
    std::uint64_t conversions() const { return conversions_; }

    void advance(std::uint64_t ticks) override;

  protected:
    std::uint16_t read_word(std::uint32_t offset) override;
    void write_word(std::uint32_t offset, std::uint16_t value) override;

  private:
    void start(std::uint16_t channel_gain);
    void complete();

    std::uint64_t conversion_ticks_;
    std::array<double, 16> inputs_{};
    std::array<std::uint16_t, 2> dacs_{};
    std::uint16_t status_ = 0;
    std::uint16_t control_ = 0;
    std::uint16_t channel_gain_ = 0;
    std::uint16_t data_ = 0;
    std::uint64_t remaining_ = 0;
    bool stuck_ = false;
    bool inject_error_ = false;
    std::uint16_t output_latch_ = 0;
    std::uint16_t direction_ = 0;
    std::uint16_t external_ = 0;
    std::uint64_t conversions_ = 0;
};

}  // namespace mitpar::devices

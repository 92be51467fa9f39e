// Digital lines (amplifier enables, limit switches).
#pragma once

#include <cstdint>

#include "hal/status.hpp"

namespace mitpar::hal {

class DigitalIo {
  public:
    // Sets the output lines selected by mask to the matching bits of value.
    virtual Status write_outputs(std::uint16_t mask, std::uint16_t value) = 0;
    virtual Status read_inputs(std::uint16_t& value) = 0;

  protected:
    ~DigitalIo() = default;
};

}  // namespace mitpar::hal

// Every servo axis's encoder and drive DAC at once, as the servo tick reads and writes
// them: one call a tick for all the readings and one for all the drives, where the
// per-channel interfaces (encoder.hpp, analog.hpp) take a call per axis. A board's
// composition implements it over its concrete drivers (board/cage/servo_drivers.hpp), on
// the same channels as the platform's AxisIo; the servo uses it when the platform has one.
#pragma once

#include <cstdint>

#include "hal/axis.hpp"
#include "hal/status.hpp"

namespace mitpar::hal {

class ServoAxisIo {
  public:
    // counts[i] is axis i's encoder (kAxisCount of them). Stops at the first failure:
    // its status, and failed_axis says which (counts of the later axes are not read).
    virtual Status read_encoders(std::int32_t* counts, unsigned& failed_axis) = 0;
    // dac_counts[i] to axis i's DAC, in axis order; the same at the first failure.
    virtual Status write_drives(const std::int16_t* dac_counts, unsigned& failed_axis) = 0;

  protected:
    ~ServoAxisIo() = default;
};

}  // namespace mitpar::hal

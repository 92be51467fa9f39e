// Analog input and output as raw converter counts; the drivers know the converters'
// widths and ranges, the services convert to engineering units.
#pragma once

#include <cstdint>

#include "hal/status.hpp"

namespace mitpar::hal {

struct AnalogRange {
    float min_volts;
    float max_volts;
    unsigned bits;
};

class AnalogInput {
  public:
    // Selects channel and gain, converts, and returns the signed counts. kNotReady is
    // never returned: the driver waits (bounded) and reports kTimeout instead.
    virtual Status read(unsigned channel, unsigned gain, std::int16_t& counts) = 0;
    virtual unsigned channel_count() const = 0;
    virtual AnalogRange range() const = 0;

  protected:
    ~AnalogInput() = default;
};

class AnalogOutput {
  public:
    virtual Status write(unsigned channel, std::int16_t counts) = 0;
    virtual unsigned channel_count() const = 0;
    virtual AnalogRange range() const = 0;

  protected:
    ~AnalogOutput() = default;
};

}  // namespace mitpar::hal

// Incremental encoder counters (32-bit, latched so a read is one consistent value).
#pragma once

#include <cstdint>

#include "hal/status.hpp"

namespace mitpar::hal {

class EncoderBank {
  public:
    virtual Status read(unsigned channel, std::int32_t& counts) = 0;
    virtual Status preset(unsigned channel, std::int32_t counts) = 0;
    virtual unsigned channel_count() const = 0;

  protected:
    ~EncoderBank() = default;
};

}  // namespace mitpar::hal

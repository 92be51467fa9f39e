// A 16-bit parallel input with handshake (the JR3 stream on the MVME340).
#pragma once

#include <cstdint>

#include "hal/status.hpp"

namespace mitpar::hal {

class ParallelInput {
  public:
    // Takes one word if the handshake says one is waiting; kNotReady otherwise.
    virtual Status read_word(std::uint16_t& word) = 0;
    // Raised when a word is waiting, if the port interrupts.
    virtual Status on_word(void (*handler)(void* context), void* context) = 0;

  protected:
    ~ParallelInput() = default;
};

}  // namespace mitpar::hal

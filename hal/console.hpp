// The operator's terminal of a board (the original system's pseudo-terminals).
#pragma once

#include <cstddef>

namespace mitpar::hal {

class Console {
  public:
    virtual void write(const char* text, std::size_t length) = 0;
    // Returns false at once when no character is waiting.
    virtual bool read_char(char& c) = 0;

  protected:
    ~Console() = default;
};

}  // namespace mitpar::hal

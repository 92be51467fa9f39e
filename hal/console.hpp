// The operator's terminal of a board (the original system's pseudo-terminals).
//
// Output is queued, never waited for: write() takes what fits in the console's transmit
// queue and drops the rest, counting every dropped character; service() hands queued
// characters to the line for as long as it takes them and returns as soon as it does
// not. The background calls service() every pass, so a reply of any length goes out
// while the board's other background work (its heartbeat among it) keeps its pace. A
// writer with more to say than room() holds the rest back and writes it on a later pass
// (firmware/common/command_console.hpp, firmware/learner/learner_console.hpp); nothing is
// dropped unless a writer ignores room().
#pragma once

#include <cstddef>
#include <cstdint>

namespace mitpar::hal {

class Console {
  public:
    virtual void write(const char* text, std::size_t length) = 0;
    // How many characters write() takes now without dropping any ('\n' counts as one).
    virtual std::size_t room() const = 0;
    // Sends queued characters while the line takes them; never waits.
    virtual void service() = 0;
    // Characters write() could not queue since start-up.
    virtual std::uint32_t dropped() const = 0;
    // Whether everything written has gone to the line (an image that leaves waits for it).
    virtual bool drained() const = 0;
    // Returns false at once when no character is waiting.
    virtual bool read_char(char& c) = 0;

  protected:
    ~Console() = default;
};

}  // namespace mitpar::hal

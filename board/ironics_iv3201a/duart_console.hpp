// Polled console on channel A of an MC68681-class DUART (the IV-3201A console is
// modelled on one; see board_table.hpp).
#pragma once

#include <cstdint>

namespace mitpar::board::iv3201a {

class DuartConsole {
  public:
    explicit constexpr DuartConsole(std::uintptr_t base) : base_(base) {}

    // 8 data bits, no parity, 1 stop bit at 9600 baud, receiver and transmitter on.
    void init();
    void put(char c);
    void write(const char* text);
    // Returns false at once when no character is waiting.
    bool try_get(char& c);

  private:
    volatile std::uint8_t& reg(unsigned index) const;

    std::uintptr_t base_;
};

}  // namespace mitpar::board::iv3201a

// Polled console on channel A of an MC68681-class DUART (the IV-3201A console is
// modelled on one; the register map is in board_table.hpp).
#pragma once

#include <cstddef>
#include <cstdint>

#include "board/common/bus.hpp"
#include "board/common/byte_registers.hpp"
#include "board/ironics_iv3201a/board_table.hpp"
#include "hal/console.hpp"

namespace mitpar::board::iv3201a {

template <Bus B>
class DuartConsole final : public hal::Console {
  public:
    constexpr DuartConsole(B& bus, std::uint32_t base) : regs_(bus, base) {}

    // 8 data bits, no parity, 1 stop bit at 9600 baud, receiver and transmitter on.
    void init() {
        using namespace duart;
        static_assert(kConsoleBaud == 9600, "only the 9600 baud clock select is tabled");
        set(reg::kInterruptMask, 0);  // polled: the console raises no interrupts
        set(reg::kCommandA, kCommandResetReceiver);
        set(reg::kCommandA, kCommandResetTransmitter);
        set(reg::kCommandA, kCommandResetErrors);
        set(reg::kCommandA, kCommandResetModePointer);
        set(reg::kModeA, kMode1EightBitsNoParity);
        set(reg::kModeA, kMode2OneStopBit);
        set(reg::kAuxControl, kAuxBaudSet2);
        set(reg::kStatusA, kClock9600Set2);
        set(reg::kCommandA, kCommandEnableRx | kCommandEnableTx);
    }

    // Waits for the transmitter without a bound: the console is the last resort for
    // fatal messages, and a DUART that never drains leaves nothing better to do.
    void put(char c) {
        while ((get(duart::reg::kStatusA) & duart::kStatusTxReady) == 0) {
        }
        set(duart::reg::kDataA, static_cast<std::uint8_t>(c));
    }

    void write(const char* text) {
        for (; *text != '\0'; ++text) {
            put_translated(*text);
        }
    }

    // Returns false at once when no character is waiting.
    bool try_get(char& c) {
        if ((get(duart::reg::kStatusA) & duart::kStatusRxReady) == 0) {
            return false;
        }
        c = static_cast<char>(get(duart::reg::kDataA));
        return true;
    }

    void write(const char* text, std::size_t length) override {
        for (std::size_t i = 0; i < length; ++i) {
            put_translated(text[i]);
        }
    }
    bool read_char(char& c) override { return try_get(c); }

  private:
    void put_translated(char c) {
        if (c == '\n') {
            put('\r');
        }
        put(c);
    }
    std::uint8_t get(unsigned reg) { return regs_.get(reg); }
    void set(unsigned reg, std::uint8_t value) { regs_.set(reg, value); }

    ByteRegisters<B, duart::kLane> regs_;
};

}  // namespace mitpar::board::iv3201a

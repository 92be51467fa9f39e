// Polled console on channel A of an MC68681-class DUART (the IV-3201A console is
// modelled on one; the register map is in board_table.hpp).
//
// The hal::Console side never waits for the transmitter: write() queues (dropping and
// counting what does not fit), service() sends while the DUART reports TX ready. Each
// '\n' goes out as "\r\n", translated as it is sent, so room() counts characters as the
// writer gave them. write_now() is for start-up, stdio and fatal messages only: it
// queues behind what is waiting and waits until the transmitter has taken all of it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "board/common/bus.hpp"
#include "board/common/byte_registers.hpp"
#include "board/common/transmit_queue.hpp"
#include "board/ironics_iv3201a/board_table.hpp"
#include "hal/console.hpp"

namespace mitpar::board::iv3201a {

// Room for the longest reply a command console writes at once (the servo's status
// text, 2,048 characters, and its prompt) with half as much again to spare.
inline constexpr std::size_t kConsoleTransmitCapacity = 4096;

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

    void write(const char* text, std::size_t length) override {
        dropped_ += static_cast<std::uint32_t>(length - queue_.push(text, length));
    }
    std::size_t room() const override { return queue_.room(); }
    void service() override {
        while (!queue_.empty() && transmitter_ready()) {
            send_next();
        }
    }
    std::uint32_t dropped() const override { return dropped_; }
    bool drained() const override { return queue_.empty(); }
    bool read_char(char& c) override { return try_get(c); }

    // Waits for the transmitter without a bound: the last resort for fatal messages (a
    // DUART that never drains leaves nothing better to do) and what stdio and start-up
    // print before the background runs.
    void write_now(const char* text, std::size_t length) {
        for (std::size_t i = 0; i < length;) {
            i += queue_.push(text + i, length - i);
            if (i < length) {
                send_waiting();
            }
        }
        while (!queue_.empty()) {
            send_waiting();
        }
    }
    void write_now(const char* text) { write_now(text, std::strlen(text)); }

    // Returns false at once when no character is waiting.
    bool try_get(char& c) {
        if ((get(duart::reg::kStatusA) & duart::kStatusRxReady) == 0) {
            return false;
        }
        c = static_cast<char>(get(duart::reg::kDataA));
        return true;
    }

  private:
    bool transmitter_ready() { return (get(duart::reg::kStatusA) & duart::kStatusTxReady) != 0; }
    // The queue's oldest character to the DUART, "\r\n" for '\n'; only when TX is ready.
    void send_next() {
        const char c = queue_.front();
        if (c == '\n' && !return_sent_) {
            set(duart::reg::kDataA, static_cast<std::uint8_t>('\r'));
            return_sent_ = true;
            return;
        }
        set(duart::reg::kDataA, static_cast<std::uint8_t>(c));
        return_sent_ = false;
        queue_.pop();
    }
    void send_waiting() {
        while (!transmitter_ready()) {
        }
        send_next();
    }
    std::uint8_t get(unsigned reg) { return regs_.get(reg); }
    void set(unsigned reg, std::uint8_t value) { regs_.set(reg, value); }

    ByteRegisters<B, duart::kLane> regs_;
    TransmitQueue<kConsoleTransmitCapacity> queue_{};
    std::uint32_t dropped_ = 0;
    bool return_sent_ = false;  // the '\r' of the '\n' at the queue's front is out
};

}  // namespace mitpar::board::iv3201a

// MC68230 ports A and B as the JR3 16-bit handshake input (hal::ParallelInput):
// mode 1 (16-bit), the tabled handshake pair interlocked, a port interrupt per word.
// read_word: PSR says whether a word is latched; PADR (high) then PBDR (low) takes
// it, which releases the handshake for the next word.
#pragma once

#include <cstdint>

#include "board/common/bus.hpp"
#include "board/common/byte_registers.hpp"
#include "board/mvme340/board_table.hpp"
#include "hal/parallel_port.hpp"

namespace mitpar::board::mvme340 {

template <Bus B>
class Mc68230Jr3Port final : public hal::ParallelInput {
  public:
    explicit Mc68230Jr3Port(B& bus, const PortConfig& config)
        : bus_(bus), config_(config), regs_(bus, config.base) {}

    // Handshakes off while the ports are set up, then on.
    hal::Status init() {
        set(reg::kPgcr, kPgcrMode16Bit);
        set(reg::kPsrr, kPsrrPirqPiack);
        set(reg::kPaddr, 0);  // all inputs
        set(reg::kPbddr, 0);
        set(reg::kPivr, config_.vector);
        set(kJr3HandshakeControl, kPcrSubmode00 | kPcrH2Interlocked | kPcrH1ServiceRequest);
        set(reg::kPgcr, kPgcrMode16Bit | kJr3HandshakeEnable);
        return bus_status(bus_);
    }

    // Handshakes and the port interrupt off (the board leaving for its monitor).
    hal::Status shutdown() {
        set(reg::kPgcr, kPgcrMode16Bit);
        set(kJr3HandshakeControl, kPcrSubmode00 | kPcrH2Interlocked);
        return bus_status(bus_);
    }

    hal::Status read_word(std::uint16_t& word) override {
        const std::uint8_t status = get(reg::kPsr);
        if (bus_.take_bus_error()) {
            return hal::Status::kBusError;
        }
        if ((status & kJr3WordStatus) == 0) {
            return hal::Status::kNotReady;
        }
        const std::uint8_t high = get(reg::kPadr);
        const std::uint8_t low = get(reg::kPbdr);
        if (bus_.take_bus_error()) {
            return hal::Status::kBusError;
        }
        word = static_cast<std::uint16_t>(high << 8 | low);
        return hal::Status::kOk;
    }

    // The handler must take the word (read_word): that is what drops the request.
    hal::Status on_word(void (*handler)(void* context), void* context) override {
        handler_ = handler;
        context_ = context;
        return hal::Status::kOk;
    }

    // The port ISR body. With no handler the word is taken and counted as dropped, so
    // a level-sensitive request cannot hang the CPU in the ISR.
    void handle_interrupt() {
        if (handler_ != nullptr) {
            handler_(context_);
            return;
        }
        std::uint16_t word = 0;
        if (read_word(word) == hal::Status::kOk) {
            ++dropped_;
        }
    }

    std::uint64_t dropped() const { return dropped_; }

  private:
    std::uint8_t get(unsigned reg) { return regs_.get(reg); }
    void set(unsigned reg, std::uint8_t value) { regs_.set(reg, value); }

    B& bus_;
    PortConfig config_;
    ByteRegisters<B, kLane> regs_;
    void (*handler_)(void*) = nullptr;
    void* context_ = nullptr;
    std::uint64_t dropped_ = 0;
};

}  // namespace mitpar::board::mvme340

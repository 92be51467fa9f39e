// The MC68230 timer as the servo tick (hal::PeriodicTick): CPR from the period and
// the PI/T clock, reload on zero, an interrupt per period (vector from TIVR).
//
// handle_interrupt() is the ISR body: it clears TSR bit 0 (which drops the request)
// and calls the registered handler. An IV-3201A interrupt entry saves only the integer
// registers unless it is the 68881-saving one (board/ironics_iv3201a/interrupts.hpp,
// FpuContext::kSaved): a handler that uses floating point needs that one
// (the servo board's tick does not: board/cage/servo_board.cpp).
#pragma once

#include <cstdint>

#include "board/common/bus.hpp"
#include "board/common/byte_registers.hpp"
#include "board/mvme340/board_table.hpp"
#include "hal/time.hpp"

namespace mitpar::board::mvme340 {

template <Bus B>
class Mc68230Tick final : public hal::PeriodicTick {
  public:
    explicit Mc68230Tick(B& bus, const TickConfig& config)
        : bus_(bus), config_(config), regs_(bus, config.base) {}

    hal::Status start(hal::Microseconds period, hal::TickHandler handler, void* context) override {
        const std::uint64_t clocks = prescaled_clocks(period);
        if (handler == nullptr || clocks <= kClocksBeyondCpr ||
            clocks - kClocksBeyondCpr > kCounterMax) {
            return hal::Status::kInvalidArgument;
        }
        const auto cpr = static_cast<std::uint32_t>(clocks - kClocksBeyondCpr);
        set(reg::kTcr, 0);  // halt before touching the preload
        handler_ = handler;
        context_ = context;
        set(reg::kTivr, config_.vector);
        set(reg::kCprh, static_cast<std::uint8_t>(cpr >> 16));
        set(reg::kCprm, static_cast<std::uint8_t>(cpr >> 8));
        set(reg::kCprl, static_cast<std::uint8_t>(cpr));
        set(reg::kTsr, kTsrZeroDetect);  // no stale expiry
        set(reg::kTcr,
            static_cast<std::uint8_t>((config_.vectored ? kTcrToutVectored : kTcrToutAutovectored) |
                                      kTcrClockPrescaled | kTcrEnable));
        period_ = (clocks * kPrescaler * 1'000'000 + config_.clock_hz / 2) / config_.clock_hz;
        return bus_status(bus_);
    }

    void stop() override {
        set(reg::kTcr, 0);
        set(reg::kTsr, kTsrZeroDetect);
        period_ = 0;
    }

    // The period the timer really runs at (the CPR is a whole number of clocks).
    hal::Microseconds period() const override { return period_; }

    void handle_interrupt() {
        set(reg::kTsr, kTsrZeroDetect);
        ++expiries_;
        elapsed_ += period_;
        if (handler_ != nullptr) {
            handler_(context_);
        }
    }

    std::uint64_t expiries() const { return expiries_; }
    // The time the expiries so far have covered (each at the period it ran at). Written
    // by the ISR: read it with the tick masked where the read could be torn.
    hal::Microseconds elapsed() const { return elapsed_; }

  private:
    static constexpr hal::Microseconds kLongestSanePeriodUs = hal::Microseconds{1} << 32;

    std::uint64_t prescaled_clocks(hal::Microseconds period) const {
        if (period > kLongestSanePeriodUs) {
            return 0;  // refused; also keeps the product below from overflowing
        }
        const std::uint64_t per_second = std::uint64_t{1'000'000} * kPrescaler;
        return (period * config_.clock_hz + per_second / 2) / per_second;
    }
    void set(unsigned reg, std::uint8_t value) { regs_.set(reg, value); }

    B& bus_;
    TickConfig config_;
    ByteRegisters<B, kLane> regs_;
    hal::TickHandler handler_ = nullptr;
    void* context_ = nullptr;
    hal::Microseconds period_ = 0;
    std::uint64_t expiries_ = 0;
    hal::Microseconds elapsed_ = 0;
};

}  // namespace mitpar::board::mvme340

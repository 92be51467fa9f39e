// MC68230 PI/T (register map and bits in board/mvme340/board_table.hpp, behaviour
// as MAME's 68230 model has it, plus the interlocked input handshake that model lacks).
//
// Timer: counts the CLK input given to advance() through the /32 prescaler; the
// first prescaled clock after enable and the one after each zero detect load CPR,
// the others decrement; reaching zero sets TSR bit 0, which (with TOUT as an enabled
// interrupt in TCR) is the timer's interrupt request until a 1 is written to TSR.
//
// Ports: mode 1 (16-bit, port A high), input only, H1 strobe / H2 interlocked. The
// sending device's words wait in a queue (the plant pushes the JR3 stream there);
// while the input latch is empty and H12 is enabled the next word is strobed in
// word_interval clocks later, setting H1S (and the port interrupt request if H1
// service requests are enabled and PSRR routes PIRQ). Reading PBDR (after PADR)
// empties the latch and clears H1S. The sender never overruns the latch: it waits
// for H2, as an interlocked handshake makes it. A word interval of 0 is a sender that
// answers H2 at once: the next word is in the latch when the read that freed it ends,
// so a CPU polling PSR finds it (the host does not time the CPU's own accesses, which
// on the board take longer than such a sender). Not modelled: mode 0/2/3 data paths,
// output handshakes, port C, TIN clock modes, DMA.
#pragma once

#include <algorithm>
#include <cstdint>
#include <deque>

#include "board/mvme340/board_table.hpp"
#include "host_sim/devices/byte_register_model.hpp"
#include "host_sim/devices/irq_line.hpp"

namespace mitpar::devices {

class Mc68230Model final : public ByteRegisterModel<Mc68230Model, board::mvme340::kLane> {
  public:
    Mc68230Model();
    ~Mc68230Model() override;  // the key function: the vtable lives in the devices library

    // Inline, with the queries below: the scheduler asks them at every instant.
    void advance(std::uint64_t clk_cycles) override {
        time_ += clk_cycles;
        catch_up();
    }
    // Time passes, but the model works it through only when it must: at its next event
    // (which so happens when the time reaches it, as with advance) or at the next
    // register access or pushed word. Every access, event and query sees what advance()
    // would have made, for a fraction of the work at the instants that are not its own
    // (time short of an event composes: the counts just fall by the time passed).
    void defer(std::uint64_t clk_cycles) {
        time_ += clk_cycles;
        if (time_ >= next_event_at()) {
            catch_up();
        }
    }

    // What a lockstep scheduler needs to advance straight to the next thing that happens
    // (kNever when nothing will): CLK cycles until the timer's next zero detect, and until
    // the port strobes the next waiting word into its latch.
    static constexpr std::uint64_t kNever = ~std::uint64_t{0};
    std::uint64_t clocks_to_zero_detect() const { return from_now(zero_detect_after_sync()); }
    std::uint64_t clocks_to_word_strobe() const { return from_now(word_strobe_after_sync()); }
    // The nearer of the two, kept as an absolute time between the accesses that can move
    // it and the event itself.
    std::uint64_t clocks_to_next_event() const {
        const std::uint64_t at = next_event_at();
        return at == kNever ? kNever : at - time_;
    }

    // The request outputs, TOUT and PIRQ, as lines (irq_line.hpp): each follows its
    // *_irq_asserted() below.
    void connect_timer_irq(std::uint32_t& requests, unsigned bit) {
        timer_line_.connect(requests, bit);
        drive_irq_lines();
    }
    void connect_port_irq(std::uint32_t& requests, unsigned bit) {
        port_line_.connect(requests, bit);
        drive_irq_lines();
    }

    // Timer side.
    bool timer_irq_asserted() const {
        namespace pit = board::mvme340;
        const std::uint8_t tout = tcr_ & pit::kTcrToutMask;
        const bool irq_enabled =
            (tout == pit::kTcrToutVectored) | (tout == pit::kTcrToutAutovectored);
        return irq_enabled & ((tsr_ & pit::kTsrZeroDetect) != 0);
    }
    bool timer_vectored() const;  // TIVR answers the acknowledge (else autovector)
    std::uint8_t timer_vector() const { return tivr_; }
    std::uint32_t counter() {
        catch_up();
        return counter_;
    }
    std::uint32_t preload() const { return cpr_; }
    std::uint64_t zero_detects() const { return zero_detects_; }

    // Port side.
    void push_word(std::uint16_t word) {
        catch_up();
        sender_.push_back(word);
        stale_ = true;
        if (strobe_at_once()) {
            drive_irq_lines();
        }
    }
    void set_word_interval(std::uint64_t clk_cycles) {
        catch_up();
        word_interval_ = clk_cycles;
        stale_ = true;
        if (strobe_at_once()) {
            drive_irq_lines();
        }
    }
    bool port_irq_asserted() const {
        namespace pit = board::mvme340;
        return h1s_ & ((pacr_ & pit::kPcrH1ServiceRequest) != 0) &
               ((psrr_ & pit::kPsrrPirqPiack) == pit::kPsrrPirqPiack);
    }
    // PIVR with the source (0: H1) in the low two bits, as the PI/T answers PIACK.
    std::uint8_t port_vector() const { return pivr_; }
    bool h2_ready() const { return !latch_full_; }
    std::size_t words_waiting() const { return sender_.size(); }
    std::uint64_t words_taken() const { return words_taken_; }

  private:
    friend ByteRegisterModel;
    // The JR3 port's three registers inline (three reads a word, a last PSR a scan), the
    // others out of line.
    // Only taking a word changes what happens next; the other reads leave the prediction.
    std::uint8_t read_register(unsigned reg) {
        namespace pit = board::mvme340;
        catch_up();
        switch (reg) {
            case pit::reg::kPsr:
                return static_cast<std::uint8_t>((h1s_ ? pit::kPsrH1s : 0) |
                                                 (latch_full_ ? 0 : pit::kPsrH2l));
            case pit::reg::kPadr:
                return static_cast<std::uint8_t>(latch_ >> 8);
            case pit::reg::kPbdr: {
                const auto low = static_cast<std::uint8_t>(latch_);
                if (h1s_) {  // the second half of a word read completes the transfer
                    h1s_ = false;
                    latch_full_ = false;
                    ++words_taken_;
                    stale_ = true;  // the latch is free: the next strobe may be due
                    strobe_at_once();
                    port_line_.drive(port_irq_asserted());  // H1S is what it hangs on
                }
                return low;
            }
            default:
                return read_other_register(reg);
        }
    }
    std::uint8_t read_other_register(unsigned reg) const;
    void write_register(unsigned reg, std::uint8_t value);

    // Works the deferred time through: the timer (prescaler, then counter) and the port.
    // Out of line: a register access mostly finds the model caught up already, and the
    // check alone keeps the inlined accesses small.
    void catch_up() {
        if (time_ != synced_) {
            work_through();
        }
    }
    void work_through();
    // After every change of what the requests depend on (TCR, TSR, H1S, PACR, PSRR).
    void drive_irq_lines() const {
        timer_line_.drive(timer_irq_asserted());
        port_line_.drive(port_irq_asserted());
    }
    // Clocks from the worked-through state (synced_) to each event.
    std::uint64_t zero_detect_after_sync() const {
        namespace pit = board::mvme340;
        if (!timer_counting()) {
            return kNever;
        }
        const std::uint64_t from = reload_pending_ ? cpr_ : counter_;
        const std::uint64_t timer_clocks =
            (reload_pending_ ? 1 : 0) + (from == 0 ? std::uint64_t{pit::kCounterMax} + 1 : from);
        return (pit::kPrescaler - prescaler_) + pit::kPrescaler * (timer_clocks - 1);
    }
    std::uint64_t word_strobe_after_sync() const {
        if (!strobe_waiting()) {
            return kNever;
        }
        return until_strobe_ == 0 ? 1 : until_strobe_;
    }
    // Time deferred is always short of both events (defer catches up on reaching one).
    std::uint64_t from_now(std::uint64_t after_sync) const {
        return after_sync == kNever ? kNever : after_sync - (time_ - synced_);
    }
    // Recomputed only after an access, a pushed word or an event: every path that sets
    // stale_ has caught up first, so synced_ is then the model's time.
    std::uint64_t next_event_at() const {
        if (stale_) {
            const std::uint64_t clocks =
                std::min(zero_detect_after_sync(), word_strobe_after_sync());
            next_event_at_ = clocks == kNever ? kNever : synced_ + clocks;
            stale_ = false;
        }
        return next_event_at_;
    }
    void write_tcr(std::uint8_t value);
    void timer_clocks(std::uint64_t clocks);
    bool timer_counting() const {
        namespace pit = board::mvme340;
        const std::uint8_t clock = tcr_ & pit::kTcrClockMask;
        const bool prescaled = clock == pit::kTcrClockPrescaled || clock == pit::kTcrClockGated;
        return (tcr_ & pit::kTcrEnable) != 0 && prescaled;
    }
    // What PGCR and PACR set up; kept in handshake_ as they are written (asked per word).
    bool handshake_configured() const {
        namespace pit = board::mvme340;
        return (pgcr_ & pit::kPgcrModeMask) == pit::kPgcrMode16Bit &&
               (pgcr_ & pit::kPgcrH12Enable) != 0 &&
               (pacr_ & pit::kPcrH2Mask) == pit::kPcrH2Interlocked;
    }
    // A word waits for the latch and the handshake takes it.
    bool strobe_waiting() const { return handshake_ && !latch_full_ && !sender_.empty(); }
    void port_clocks(std::uint64_t cycles);
    void strobe_word();
    // With a word interval of 0, after anything that may free the latch or start the
    // handshake: true if a word was strobed (the caller drives the request lines).
    bool strobe_at_once() {
        if (word_interval_ != 0 || !strobe_waiting()) {
            return false;
        }
        strobe_word();
        return true;
    }

    // Timer.
    std::uint8_t tcr_ = 0;
    std::uint8_t tivr_;
    std::uint32_t cpr_ = 0;
    std::uint32_t counter_ = 0;
    std::uint8_t tsr_ = 0;
    std::uint32_t prescaler_ = 0;
    bool reload_pending_ = false;
    std::uint64_t zero_detects_ = 0;

    // Ports.
    std::uint8_t pgcr_ = 0;
    std::uint8_t psrr_ = 0;
    std::uint8_t paddr_ = 0;
    std::uint8_t pbddr_ = 0;
    std::uint8_t pcddr_ = 0;
    std::uint8_t pivr_;
    std::uint8_t pacr_ = 0;
    std::uint8_t pbcr_ = 0;
    std::uint8_t pcdr_ = 0;
    bool handshake_ = false;  // handshake_configured()
    std::deque<std::uint16_t> sender_;
    std::uint64_t word_interval_ = 1;
    std::uint64_t until_strobe_ = 0;
    bool latch_full_ = false;
    std::uint16_t latch_ = 0;
    bool h1s_ = false;
    std::uint64_t words_taken_ = 0;

    // Time: the model's (time_), the part worked through (synced_), the next event.
    std::uint64_t time_ = 0;
    std::uint64_t synced_ = 0;
    mutable std::uint64_t next_event_at_ = kNever;
    mutable bool stale_ = true;

    IrqLine timer_line_;
    IrqLine port_line_;
};

extern template class ByteRegisterModel<Mc68230Model, board::mvme340::kLane>;

}  // namespace mitpar::devices

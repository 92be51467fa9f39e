#include "host_sim/devices/mc68230_model.hpp"

#include "board/mvme340/board_table.hpp"

namespace mitpar::devices {

namespace pit = board::mvme340;

template class ByteRegisterModel<Mc68230Model, pit::kLane>;

Mc68230Model::~Mc68230Model() = default;

Mc68230Model::Mc68230Model() : tivr_(pit::kResetVector), pivr_(pit::kResetVector) {}

bool Mc68230Model::timer_vectored() const {
    return (tcr_ & pit::kTcrToutMask) == pit::kTcrToutVectored;
}

void Mc68230Model::work_through() {
    const std::uint64_t clk_cycles = time_ - synced_;
    synced_ = time_;
    if (timer_counting()) {
        const std::uint64_t total = prescaler_ + clk_cycles;
        prescaler_ = static_cast<std::uint32_t>(total % pit::kPrescaler);
        const std::uint64_t clocks = total / pit::kPrescaler;
        // Mostly a plain count down, short of zero: timer_clocks' first step inline.
        if (!reload_pending_ && clocks < counter_) {
            counter_ -= static_cast<std::uint32_t>(clocks);
        } else {
            timer_clocks(clocks);
        }
    }
    port_clocks(clk_cycles);
    if (synced_ >= next_event_at_) {
        stale_ = true;  // the predicted event happened: predict the next one
    }
    drive_irq_lines();  // a zero detect or a strobe may have raised a request
}

void Mc68230Model::port_clocks(std::uint64_t cycles) {
    if (cycles == 0 || !strobe_waiting()) {
        return;
    }
    if (until_strobe_ > cycles) {
        until_strobe_ -= cycles;
        return;
    }
    strobe_word();
}

// Prescaled clocks in closed form: a load takes one clock, then the counter needs as many
// decrements as it holds to reach zero (from zero it wraps through the full 24 bits).
void Mc68230Model::timer_clocks(std::uint64_t clocks) {
    while (clocks > 0) {
        if (reload_pending_) {
            counter_ = cpr_;
            reload_pending_ = false;
            --clocks;
            continue;
        }
        const std::uint64_t to_zero =
            counter_ == 0 ? std::uint64_t{pit::kCounterMax} + 1 : counter_;
        if (clocks < to_zero) {
            counter_ = static_cast<std::uint32_t>((counter_ - clocks) & pit::kCounterMax);
            return;
        }
        clocks -= to_zero;
        counter_ = 0;
        tsr_ |= pit::kTsrZeroDetect;
        ++zero_detects_;
        reload_pending_ = (tcr_ & pit::kTcrRollOver) == 0;
    }
}

void Mc68230Model::strobe_word() {
    latch_ = sender_.front();
    sender_.pop_front();
    latch_full_ = true;
    h1s_ = true;
    until_strobe_ = word_interval_;
}

void Mc68230Model::write_tcr(std::uint8_t value) {
    const bool starting = (tcr_ & pit::kTcrEnable) == 0 && (value & pit::kTcrEnable) != 0;
    tcr_ = value & static_cast<std::uint8_t>(~0x08);  // bit 3 is unused and reads 0
    if (starting) {
        prescaler_ = 0;
        reload_pending_ = true;
    }
}

std::uint8_t Mc68230Model::read_other_register(unsigned reg) const {
    switch (reg) {
        case pit::reg::kPgcr:
            return pgcr_;
        case pit::reg::kPsrr:
            return psrr_ & 0x7F;
        case pit::reg::kPaddr:
            return paddr_;
        case pit::reg::kPbddr:
            return pbddr_;
        case pit::reg::kPcddr:
            return pcddr_;
        case pit::reg::kPivr:
            return pivr_;
        case pit::reg::kPacr:
            return pacr_;
        case pit::reg::kPbcr:
            return pbcr_;
        case pit::reg::kPaar:
            return static_cast<std::uint8_t>(latch_ >> 8);
        case pit::reg::kPbar:
            return static_cast<std::uint8_t>(latch_);
        case pit::reg::kPcdr:
            return pcdr_;
        case pit::reg::kTcr:
            return tcr_;
        case pit::reg::kTivr:
            return tivr_;
        case pit::reg::kCprh:
            return static_cast<std::uint8_t>(cpr_ >> 16);
        case pit::reg::kCprm:
            return static_cast<std::uint8_t>(cpr_ >> 8);
        case pit::reg::kCprl:
            return static_cast<std::uint8_t>(cpr_);
        case pit::reg::kCntrh:
            return static_cast<std::uint8_t>(counter_ >> 16);
        case pit::reg::kCntrm:
            return static_cast<std::uint8_t>(counter_ >> 8);
        case pit::reg::kCntrl:
            return static_cast<std::uint8_t>(counter_);
        case pit::reg::kTsr:
            return tsr_;
        default:
            return 0x00;  // unused register numbers read as zero
    }
}

void Mc68230Model::write_register(unsigned reg, std::uint8_t value) {
    catch_up();
    stale_ = true;
    switch (reg) {
        case pit::reg::kPgcr:
            pgcr_ = value;
            handshake_ = handshake_configured();
            break;
        case pit::reg::kPsrr:
            psrr_ = value & 0x7F;
            break;
        case pit::reg::kPaddr:
            paddr_ = value;
            break;
        case pit::reg::kPbddr:
            pbddr_ = value;
            break;
        case pit::reg::kPcddr:
            pcddr_ = value;
            break;
        case pit::reg::kPivr:
            pivr_ = value & 0xFC;  // the low two bits carry the source at PIACK
            break;
        case pit::reg::kPacr:
            pacr_ = value;
            handshake_ = handshake_configured();
            break;
        case pit::reg::kPbcr:
            pbcr_ = value;
            break;
        case pit::reg::kPcdr:
            pcdr_ = value;
            break;
        case pit::reg::kTcr:
            write_tcr(value);
            break;
        case pit::reg::kTivr:
            tivr_ = value;
            break;
        case pit::reg::kCprh:
            cpr_ = (cpr_ & 0x00FFFF) | std::uint32_t{value} << 16;
            break;
        case pit::reg::kCprm:
            cpr_ = (cpr_ & 0xFF00FF) | std::uint32_t{value} << 8;
            break;
        case pit::reg::kCprl:
            cpr_ = (cpr_ & 0xFFFF00) | value;
            break;
        case pit::reg::kTsr:
            tsr_ &= static_cast<std::uint8_t>(~(value & pit::kTsrZeroDetect));
            break;
        default:
            break;  // data registers of input ports, PSR levels, counters: read-only here
    }
    strobe_at_once();
    drive_irq_lines();
}

}  // namespace mitpar::devices

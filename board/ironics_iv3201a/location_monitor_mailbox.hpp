// The IV-3201A mailbox as a hal::Mailbox: ringing a board is one byte write to its
// A16 mailbox address; our own doorbell is a local interrupt that handle_interrupt()
// acknowledges (write 1 to the pending bit) before calling the registered handler.
// A doorbell carries no data: the receiver also polls its rings on its tick, so a lost
// doorbell delays a message and loses none (hal/messaging/channel.hpp).
#pragma once

#include <cstdint>

#include "board/common/bus.hpp"
#include "board/common/byte_registers.hpp"
#include "board/ironics_iv3201a/board_table.hpp"
#include "hal/mailbox.hpp"

namespace mitpar::board::iv3201a {

struct MailboxConfig {
    std::uint32_t local_base;                      // our mailbox registers
    std::uint32_t ring_address[hal::kBoardCount];  // each board's mailbox, local view
    std::uint8_t vector;
    std::uint8_t level;
};

template <Bus B>
class LocationMonitorMailbox final : public hal::Mailbox {
  public:
    LocationMonitorMailbox(B& bus, const MailboxConfig& config)
        : bus_(bus), config_(config), regs_(bus, config.local_base) {}

    // Vector, a clear of any stale doorbell, then the enable at the tabled level.
    hal::Status init() {
        set(mailbox::reg::kVector, config_.vector);
        set(mailbox::reg::kStatus, mailbox::kStatusPending | mailbox::kStatusRungAgain);
        set(mailbox::reg::kControl,
            static_cast<std::uint8_t>(mailbox::kControlEnable |
                                      (config_.level & mailbox::kControlLevelMask)));
        return bus_status(bus_);
    }

    // The doorbell interrupt off and any pending ring cleared (the board leaving for its
    // monitor, whose vector table knows nothing of it).
    hal::Status shutdown() {
        set(mailbox::reg::kControl, 0);
        set(mailbox::reg::kStatus, mailbox::kStatusPending | mailbox::kStatusRungAgain);
        return bus_status(bus_);
    }

    hal::Status ring(hal::BoardId board) override {
        const unsigned index = hal::index_of(board);
        if (index >= hal::kBoardCount) {
            return hal::Status::kInvalidArgument;
        }
        bus_.write8(config_.ring_address[index], mailbox::kRingValue);
        return bus_status(bus_);
    }

    void on_doorbell(hal::DoorbellHandler handler, void* context) override {
        handler_ = handler;
        context_ = context;
    }

    // The mailbox ISR body: acknowledge first, so a ring during the handler raises a
    // new interrupt instead of being cleared unseen.
    void handle_interrupt() {
        set(mailbox::reg::kStatus, mailbox::kStatusPending | mailbox::kStatusRungAgain);
        if (handler_ != nullptr) {
            handler_(context_);
        }
    }

  private:
    void set(unsigned reg, std::uint8_t value) { regs_.set(reg, value); }

    B& bus_;
    MailboxConfig config_;
    ByteRegisters<B, mailbox::kLane> regs_;
    hal::DoorbellHandler handler_ = nullptr;
    void* context_ = nullptr;
};

}  // namespace mitpar::board::iv3201a

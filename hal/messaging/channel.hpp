// A ring plus the mailbox doorbell (RTEMS shmdr style): the sender rings the consumer
// after each successful enqueue; the receiving board drains its rings when woken by the
// doorbell AND on every tick, so a lost doorbell only delays a message, never loses it.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/board_id.hpp"
#include "hal/mailbox.hpp"
#include "hal/messaging/envelope.hpp"
#include "hal/messaging/ring.hpp"
#include "hal/shared_window.hpp"
#include "hal/status.hpp"

namespace mitpar::hal::messaging {

class Sender {
  public:
    // `mailbox` may be null for a channel read by polling only (the host reading the
    // memory board has no doorbell).
    Status attach(SharedWindow ring, Mailbox* mailbox, BoardId consumer);
    // The ring's verdict (kOverflow when full). A failed doorbell is counted, not
    // returned: the message is queued and the consumer's tick will find it.
    Status send(std::uint16_t type, const std::uint32_t* payload, std::uint16_t length);
    Status send(const Message& message) {
        return send(message.type, message.payload, message.length);
    }
    const RingProducer& ring() const { return ring_; }
    std::uint32_t doorbell_failures() const { return doorbell_failures_; }

  private:
    RingProducer ring_{};
    Mailbox* mailbox_ = nullptr;
    BoardId consumer_ = BoardId::kServo;
    std::uint32_t doorbell_failures_ = 0;
};

using MessageHandler = void (*)(void* context, const Message& message);

// All receive rings of one board, behind that board's single doorbell.
class ReceiveEndpoint {
  public:
    static constexpr std::size_t kMaxChannels = 8;

    // Registers the doorbell handler (it only latches a flag; it runs in interrupt
    // context on the boards).
    void listen(Mailbox& mailbox);
    // kOverflow when kMaxChannels are in use, else the ring's attach verdict.
    Status add_channel(SharedWindow ring, MessageHandler handler, void* context);
    // From the main loop: drains (up to `budget` slots per channel) only if the doorbell
    // rang since the last drain. Returns the messages handed over.
    unsigned on_wake(unsigned budget);
    // From the tick: drains whether or not a doorbell came.
    unsigned on_tick(unsigned budget);

    std::size_t channel_count() const { return count_; }
    const RingConsumer& channel(std::size_t index) const { return channels_[index].ring; }
    std::uint32_t doorbells() const { return doorbells_; }

  private:
    struct Channel {
        RingConsumer ring{};
        MessageHandler handler = nullptr;
        void* context = nullptr;
    };

    static void on_doorbell(void* context);
    unsigned drain_all(unsigned budget);

    Channel channels_[kMaxChannels] = {};
    std::size_t count_ = 0;
    volatile bool rung_ = false;
    volatile std::uint32_t doorbells_ = 0;
};

}  // namespace mitpar::hal::messaging

#include "hal/messaging/channel.hpp"

namespace mitpar::hal::messaging {

Status Sender::attach(SharedWindow ring, Mailbox* mailbox, BoardId consumer) {
    mailbox_ = mailbox;
    consumer_ = consumer;
    return ring_.attach(ring);
}

Status Sender::send(std::uint16_t type, const std::uint32_t* payload, std::uint16_t length) {
    const Status status = ring_.push(type, payload, length);
    if (status == Status::kOk && mailbox_ != nullptr && mailbox_->ring(consumer_) != Status::kOk) {
        ++doorbell_failures_;
    }
    return status;
}

void ReceiveEndpoint::listen(Mailbox& mailbox) {
    mailbox.on_doorbell(&ReceiveEndpoint::on_doorbell, this);
}

void ReceiveEndpoint::on_doorbell(void* context) {
    auto* self = static_cast<ReceiveEndpoint*>(context);
    self->rung_ = true;
    self->doorbells_ = self->doorbells_ + 1;  // local RAM, written only here
}

Status ReceiveEndpoint::add_channel(SharedWindow ring, MessageHandler handler, void* context) {
    if (count_ == kMaxChannels) {
        return Status::kOverflow;
    }
    if (handler == nullptr) {
        return Status::kInvalidArgument;
    }
    Channel& channel = channels_[count_];
    if (const Status status = channel.ring.attach(ring); status != Status::kOk) {
        return status;
    }
    channel.handler = handler;
    channel.context = context;
    ++count_;
    return Status::kOk;
}

unsigned ReceiveEndpoint::on_wake(unsigned budget) {
    if (!rung_) {
        return 0;
    }
    return drain_all(budget);
}

unsigned ReceiveEndpoint::on_tick(unsigned budget) {
    return drain_all(budget);
}

unsigned ReceiveEndpoint::drain_all(unsigned budget) {
    // Clear before draining: a doorbell arriving during the drain sets it again, and its
    // message is found either now or on the next wake.
    rung_ = false;
    unsigned delivered = 0;
    for (std::size_t i = 0; i < count_; ++i) {
        Channel& channel = channels_[i];
        delivered += channel.ring.drain(
            [&channel](const Message& message) { channel.handler(channel.context, message); },
            budget);
    }
    return delivered;
}

}  // namespace mitpar::hal::messaging

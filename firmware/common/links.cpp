#include "firmware/common/links.hpp"

namespace mitpar::firmware {

namespace msg = hal::messaging;

hal::Status find_channel(hal::SharedWindow block, std::uint16_t id, msg::ChannelKind kind,
                         hal::SharedWindow& out) {
    msg::SharedBlock directory;
    const msg::BlockResult attached = directory.attach(block);
    if (!attached.ok()) {
        return attached.status;
    }
    return directory.channel(id, kind, out).status;
}

hal::Status receive_channel(msg::ReceiveEndpoint& endpoint, hal::SharedWindow block,
                            std::uint16_t id, msg::MessageHandler handler, void* context) {
    hal::SharedWindow ring;
    const hal::Status status = find_channel(block, id, msg::ChannelKind::kRing, ring);
    return status != hal::Status::kOk ? status : endpoint.add_channel(ring, handler, context);
}

hal::Status RingLink::attach(hal::SharedWindow block, std::uint16_t id, hal::Mailbox* mailbox,
                             hal::BoardId consumer) {
    hal::SharedWindow ring;
    hal::Status status = find_channel(block, id, msg::ChannelKind::kRing, ring);
    if (status == hal::Status::kOk) {
        status = sender_.attach(ring, mailbox, consumer);
    }
    attached_ = status == hal::Status::kOk;
    return status;
}

hal::Status TopicOut::attach(hal::SharedWindow block, std::uint16_t id) {
    hal::SharedWindow topic;
    hal::Status status = find_channel(block, id, msg::ChannelKind::kTopic, topic);
    if (status == hal::Status::kOk) {
        status = writer_.attach(topic);
    }
    attached_ = status == hal::Status::kOk;
    return status;
}

hal::Status TopicIn::attach(hal::SharedWindow block, std::uint16_t id) {
    hal::SharedWindow topic;
    hal::Status status = find_channel(block, id, msg::ChannelKind::kTopic, topic);
    if (status == hal::Status::kOk) {
        status = reader_.attach(topic);
    }
    attached_ = status == hal::Status::kOk;
    return status;
}

hal::Status PeerLink::attach(const hal::SharedWindow (&peer_dpram)[hal::kBoardCount],
                             hal::Mailbox& mailbox) {
    const hal::SharedWindow block = peer_dpram[hal::index_of(peer_)];
    return ring_ != nullptr ? ring_->attach(block, id_, &mailbox, peer_)
                            : topic_->attach(block, id_);
}

bool HeartbeatWatch::alive(bool have_counter, std::uint32_t counter, hal::Microseconds now,
                           hal::Microseconds timeout) {
    if (!started_) {
        start(now);
    }
    if (have_counter && (!heard_ || counter != counter_)) {
        heard_ = true;
        counter_ = counter;
        last_change_ = now;
    }
    return now - last_change_ < timeout;
}

}  // namespace mitpar::firmware

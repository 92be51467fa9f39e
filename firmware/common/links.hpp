// The image side of the cell's channels (firmware/protocol/cell_channels.hpp): one object per
// channel an image writes or reads in a shared block, attached by channel id. A link to a peer's
// block attaches when that peer has formatted it; until then attach() says kNotReady
// (normal at boot: the images call it again on later passes) and sends fail kNotReady.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/messages.hpp"
#include "hal/board_id.hpp"
#include "hal/mailbox.hpp"
#include "hal/messaging/channel.hpp"
#include "hal/messaging/shared_block.hpp"
#include "hal/messaging/topic.hpp"
#include "hal/shared_window.hpp"
#include "hal/status.hpp"
#include "hal/time.hpp"

namespace mitpar::firmware {

// The window of channel `id` of `kind` in the block at the start of `block`.
hal::Status find_channel(hal::SharedWindow block, std::uint16_t id,
                         hal::messaging::ChannelKind kind, hal::SharedWindow& out);

// Adds the ring `id` of this board's own (formatted) block to its endpoint.
hal::Status receive_channel(hal::messaging::ReceiveEndpoint& endpoint, hal::SharedWindow block,
                            std::uint16_t id, hal::messaging::MessageHandler handler,
                            void* context);

// A ring this board produces into; rings `consumer` after each message (mailbox may be
// null: the consumer polls, e.g. the host reading the memory board).
class RingLink {
  public:
    hal::Status attach(hal::SharedWindow block, std::uint16_t id, hal::Mailbox* mailbox,
                       hal::BoardId consumer);
    bool attached() const { return attached_; }

    template <typename M>
    hal::Status send(const M& message) {
        if (!attached_) {
            return hal::Status::kNotReady;
        }
        protocol::Words<M> wire;
        protocol::encode(message, wire);
        return sender_.send(wire.kType, wire.payload, wire.kLength);
    }
    const hal::messaging::Sender& sender() const { return sender_; }

  private:
    hal::messaging::Sender sender_{};
    bool attached_ = false;
};

// A latest-value topic this board writes.
class TopicOut {
  public:
    hal::Status attach(hal::SharedWindow block, std::uint16_t id);
    bool attached() const { return attached_; }

    template <typename M>
    hal::Status publish(const M& message) {
        if (!attached_) {
            return hal::Status::kNotReady;
        }
        protocol::Words<M> wire;
        protocol::encode(message, wire);
        return writer_.publish(wire.kType, wire.payload, wire.kLength);
    }

  private:
    hal::messaging::TopicWriter writer_{};
    bool attached_ = false;
};

// A latest-value topic this board reads.
class TopicIn {
  public:
    hal::Status attach(hal::SharedWindow block, std::uint16_t id);
    bool attached() const { return attached_; }

    // kOk with the newest value decoded (update says how new), kNotReady (not attached or
    // never written or busy), kCorrupt (a bad record or a value of another type).
    template <typename M>
    hal::Status read(M& out, hal::messaging::TopicUpdate& update) {
        if (!attached_) {
            return hal::Status::kNotReady;
        }
        const hal::Status status = reader_.read(wire_, update);
        return status != hal::Status::kOk ? status : protocol::decode(wire_, out);
    }
    // False while a read could only repeat the value already read (TopicReader::has_news).
    bool has_news() const { return attached_ && reader_.has_news(); }
    const hal::messaging::TopicReaderStats& stats() const { return reader_.stats(); }

  private:
    hal::messaging::TopicReader reader_{};
    hal::messaging::Message wire_{};  // kept, not rebuilt (zeroed) on every read
    bool attached_ = false;
};

// One link of an image into a peer's block: a ring this board produces into (the peer,
// the block's owner, consumes it and is rung) or a topic it writes there.
class PeerLink {
  public:
    static PeerLink ring(RingLink& link, hal::BoardId peer, std::uint16_t id) {
        return PeerLink(&link, nullptr, peer, id);
    }
    static PeerLink topic(TopicOut& link, hal::BoardId peer, std::uint16_t id) {
        return PeerLink(nullptr, &link, peer, id);
    }
    bool attached() const { return ring_ != nullptr ? ring_->attached() : topic_->attached(); }
    hal::Status attach(const hal::SharedWindow (&peer_dpram)[hal::kBoardCount],
                       hal::Mailbox& mailbox);

  private:
    PeerLink(RingLink* ring, TopicOut* topic, hal::BoardId peer, std::uint16_t id)
        : ring_(ring), topic_(topic), peer_(peer), id_(id) {}

    RingLink* ring_;  // one of ring_ and topic_
    TopicOut* topic_;
    hal::BoardId peer_;
    std::uint16_t id_;
};

// An image's links into its peers' blocks. A peer formats its block when it starts, so an
// image attaches what it can at its own start and tries the rest again on later passes.
// peer_dpram is each board's DPRAM as this board sees it (hal/platform.hpp), read at
// each try; mailbox rings a ring's consumer.
template <std::size_t N>
class PeerLinks {
  public:
    PeerLinks(const hal::SharedWindow (&peer_dpram)[hal::kBoardCount], hal::Mailbox& mailbox,
              const std::array<PeerLink, N>& links)
        : peer_dpram_(peer_dpram), mailbox_(mailbox), links_(links) {}

    // Tries each link not attached yet, in order.
    void try_attach() {
        for (PeerLink& link : links_) {
            if (!link.attached()) {
                link.attach(peer_dpram_, mailbox_);
            }
        }
    }
    // Tries one link not attached yet, the links taking turns: an attach reads and checks
    // the peer's directory, so a tick that retries does one such read, not N. True when
    // that link attached.
    bool try_attach_next() {
        for (std::size_t k = 0; k < N; ++k) {
            PeerLink& link = links_[(next_ + k) % N];
            if (!link.attached()) {
                next_ = (next_ + k + 1) % N;
                return link.attach(peer_dpram_, mailbox_) == hal::Status::kOk;
            }
        }
        return false;
    }
    bool attached() const {
        for (const PeerLink& link : links_) {
            if (!link.attached()) {
                return false;
            }
        }
        return true;
    }

  private:
    const hal::SharedWindow (&peer_dpram_)[hal::kBoardCount];
    hal::Mailbox& mailbox_;
    std::array<PeerLink, N> links_;
    std::size_t next_ = 0;  // where try_attach_next() looks first
};

// A heartbeat topic's liveness as a reader sees it: the counter must change within
// `timeout` (a full timeout of grace from start()).
class HeartbeatWatch {
  public:
    void start(hal::Microseconds now) {
        last_change_ = now;
        started_ = true;
    }
    // The newest counter read (or none): false once it stayed unchanged too long.
    bool alive(bool have_counter, std::uint32_t counter, hal::Microseconds now,
               hal::Microseconds timeout);
    hal::Microseconds age(hal::Microseconds now) const { return now - last_change_; }
    bool heard() const { return heard_; }

  private:
    hal::Microseconds last_change_ = 0;
    std::uint32_t counter_ = 0;
    bool heard_ = false;
    bool started_ = false;
};

}  // namespace mitpar::firmware

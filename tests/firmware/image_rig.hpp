// One product image in the engine's cage (the boards' driver sets on the device models,
// the lockstep scheduler), and what a test needs to stand in for the boards it does not
// run: a peer's block formatted as that board would, ring readers and writers, topics.
#pragma once

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "firmware/protocol/cell_channels.hpp"
#include "firmware/protocol/messages.hpp"
#include "hal/messaging/channel.hpp"
#include "hal/messaging/ring.hpp"
#include "hal/messaging/shared_block.hpp"
#include "hal/messaging/topic.hpp"
#include "host_sim/engine/cage_model.hpp"
#include "host_sim/engine/scheduler.hpp"
#include "host_sim/plant/presets.hpp"

namespace mitpar::firmware::image_test {

using engine::kMillisecond;
using engine::SimTime;
using hal::BoardId;
namespace msg = hal::messaging;
using msg::ChannelKind;
using msg::ChannelSpec;

struct CellRig {
    explicit CellRig(std::uint64_t seed = 1)
        : cage(plant::preset("coke_can"), seed), scheduler(cage) {}

    hal::SharedWindow dpram(BoardId board) { return cage.processor(board).own_dpram; }

    // Formats a block as its absent owner would at boot.
    template <std::size_t N>
    void format_as(BoardId owner, const ChannelSpec (&specs)[N]) {
        ASSERT_TRUE(msg::format_block(dpram(owner), owner, specs, N).ok());
    }

    hal::SharedWindow channel(hal::SharedWindow block, std::uint16_t id, ChannelKind kind) {
        msg::SharedBlock directory;
        EXPECT_TRUE(directory.attach(block).ok());
        hal::SharedWindow out;
        EXPECT_TRUE(directory.channel(id, kind, out).ok());
        return out;
    }

    // A test-side producer into a ring (no doorbell: the image's tick or poll finds it).
    msg::RingProducer producer(hal::SharedWindow block, std::uint16_t id) {
        msg::RingProducer ring;
        EXPECT_EQ(ring.attach(channel(block, id, ChannelKind::kRing)), hal::Status::kOk);
        return ring;
    }
    msg::RingConsumer consumer(hal::SharedWindow block, std::uint16_t id) {
        msg::RingConsumer ring;
        EXPECT_EQ(ring.attach(channel(block, id, ChannelKind::kRing)), hal::Status::kOk);
        return ring;
    }

    // Runs until the stop condition or `limit` (absolute); returns when it stopped.
    template <typename Predicate>
    SimTime run_until(SimTime limit, Predicate& predicate) {
        const engine::RunResult result = scheduler.run_until(
            limit, [](void* context) { return (*static_cast<Predicate*>(context))(); }, &predicate);
        EXPECT_TRUE(result.reason == engine::StopReason::kCondition ||
                    result.reason == engine::StopReason::kTimeLimit)
            << result.message;
        return result.time;
    }
    bool amplifiers_on() const {
        return (const_cast<engine::CageModel&>(cage).dt1401().driven_lines() & 0x3F) != 0;
    }

    engine::CageModel cage;
    engine::Scheduler scheduler;
};

template <typename M>
hal::Status push(msg::RingProducer& ring, const M& message) {
    msg::Message wire;
    protocol::encode(message, wire);
    return ring.push(wire.type, wire.payload, wire.length);
}

// Every message waiting in a ring, decoded as M where the type matches.
inline std::vector<msg::Message> drain(msg::RingConsumer& ring) {
    std::vector<msg::Message> out;
    ring.drain([&](const msg::Message& m) { out.push_back(m); }, 1000);
    return out;
}

template <typename M>
std::vector<M> of_type(const std::vector<msg::Message>& messages) {
    std::vector<M> out;
    for (const msg::Message& m : messages) {
        M decoded;
        if (m.type == static_cast<std::uint16_t>(M::kType) &&
            protocol::decode(m, decoded) == hal::Status::kOk) {
            out.push_back(decoded);
        }
    }
    return out;
}

// A latest-value writer standing in for another board (the learner's heartbeat).
struct TopicStandIn {
    TopicStandIn(CellRig& rig, hal::SharedWindow block, std::uint16_t id) {
        EXPECT_EQ(writer.attach(rig.channel(block, id, ChannelKind::kTopic)), hal::Status::kOk);
    }
    template <typename M>
    void publish(const M& message) {
        msg::Message wire;
        protocol::encode(message, wire);
        ASSERT_EQ(writer.publish(wire.type, wire.payload, wire.length), hal::Status::kOk);
    }
    msg::TopicWriter writer;
};

template <typename M>
bool read_topic(CellRig& rig, hal::SharedWindow block, std::uint16_t id, M& out) {
    msg::TopicReader reader;
    if (reader.attach(rig.channel(block, id, ChannelKind::kTopic)) != hal::Status::kOk) {
        return false;
    }
    msg::Message wire;
    msg::TopicUpdate update;
    return reader.read(wire, update) == hal::Status::kOk &&
           protocol::decode(wire, out) == hal::Status::kOk;
}

}  // namespace mitpar::firmware::image_test

#include "firmware/common/links.hpp"

#include <gtest/gtest.h>

#include "firmware/protocol/cell_channels.hpp"
#include "hal/messaging/shared_block.hpp"
#include "tests/hal/messaging/fake_mailbox.hpp"
#include "tests/hal/messaging/word_buffer.hpp"

namespace mitpar::firmware {
namespace {

using hal::BoardId;
using hal::Status;
namespace msg = hal::messaging;

// The servo's view of the cell: the learner's and force_io's DPRAM, formatted by their
// owners when the test says so.
struct ServoView {
    ServoView()
        : learner(msg::block_words(protocol::kLearnerDpram,
                                   protocol::count_of(protocol::kLearnerDpram))),
          force_io(msg::block_words(protocol::kForceIoDpram,
                                    protocol::count_of(protocol::kForceIoDpram))) {
        peer_dpram[hal::index_of(BoardId::kForceIo)] = force_io.window();
        peer_dpram[hal::index_of(BoardId::kLearner)] = learner.window();
        bus.port(BoardId::kLearner)
            .on_doorbell([](void* n) { ++*static_cast<int*>(n); }, &learner_doorbells);
    }
    void format_learner() {
        ASSERT_TRUE(msg::format_block(learner.window(), BoardId::kLearner, protocol::kLearnerDpram,
                                      protocol::count_of(protocol::kLearnerDpram))
                        .ok());
    }
    void format_force_io() {
        ASSERT_TRUE(msg::format_block(force_io.window(), BoardId::kForceIo, protocol::kForceIoDpram,
                                      protocol::count_of(protocol::kForceIoDpram))
                        .ok());
    }

    msg::test::WordBuffer learner;
    msg::test::WordBuffer force_io;
    hal::SharedWindow peer_dpram[hal::kBoardCount] = {};
    msg::test::FakeMailboxBus bus;
    int learner_doorbells = 0;
};

// The servo's links to both peers: two in the learner's block, one in force_io's.
struct ServoLinks {
    ServoView view;
    RingLink to_learner;
    TopicOut status;
    RingLink to_force_io;
    PeerLinks<3> peers{view.peer_dpram,
                       view.bus.port(BoardId::kServo),
                       {PeerLink::ring(to_learner, BoardId::kLearner, protocol::kServoEvents),
                        PeerLink::topic(status, BoardId::kLearner, protocol::kServoStatus),
                        PeerLink::ring(to_force_io, BoardId::kForceIo, protocol::kMoveEvents)}};
};

TEST(PeerLinks, AttachWhatIsFormattedAndTheRestOnALaterTry) {
    ServoLinks links;
    auto& [view, to_learner, status, to_force_io, peers] = links;

    view.format_learner();
    peers.try_attach();
    EXPECT_TRUE(to_learner.attached());
    EXPECT_TRUE(status.attached());
    EXPECT_FALSE(to_force_io.attached());  // force_io has not formatted its block yet
    EXPECT_FALSE(peers.attached());

    view.format_force_io();
    peers.try_attach();
    EXPECT_TRUE(to_force_io.attached());
    EXPECT_TRUE(peers.attached());
}

TEST(PeerLinks, TryAttachNextTriesOneLinkATimeTakingTurns) {
    ServoLinks links;
    auto& [view, to_learner, status, to_force_io, peers] = links;

    // The learner has not formatted its block: its two links fail in turn, and force_io's
    // is not held up behind them.
    view.format_force_io();
    EXPECT_FALSE(peers.try_attach_next());
    EXPECT_FALSE(peers.try_attach_next());
    EXPECT_FALSE(to_force_io.attached());
    EXPECT_TRUE(peers.try_attach_next());
    EXPECT_TRUE(to_force_io.attached());
    EXPECT_FALSE(to_learner.attached());

    view.format_learner();
    EXPECT_TRUE(peers.try_attach_next());
    EXPECT_TRUE(to_learner.attached());
    EXPECT_FALSE(status.attached()) << "one link a try";
    EXPECT_TRUE(peers.try_attach_next());
    EXPECT_TRUE(peers.attached());
    EXPECT_FALSE(peers.try_attach_next()) << "nothing left to attach";
}

TEST(PeerLinks, ARingRingsThePeerWhoseBlockItIsIn) {
    ServoView view;
    view.format_learner();
    RingLink to_learner;
    PeerLinks<1> peers(view.peer_dpram, view.bus.port(BoardId::kServo),
                       {PeerLink::ring(to_learner, BoardId::kLearner, protocol::kServoEvents)});
    peers.try_attach();
    ASSERT_TRUE(peers.attached());

    EXPECT_EQ(to_learner.send(protocol::MoveDone{}), Status::kOk);
    EXPECT_EQ(view.learner_doorbells, 1);
}

}  // namespace
}  // namespace mitpar::firmware

#include "board/mvme340/jr3_port.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "board/cage/cage_table.hpp"
#include "host_sim/devices/mc68230_model.hpp"
#include "host_sim/devices/model_bus.hpp"
#include "host_sim/devices/recording_bus.hpp"

namespace mitpar::board::mvme340 {
namespace {

using devices::AccessSize;
using devices::read_access;
using devices::write_access;
using hal::Status;

constexpr std::uint32_t kBase = cage::kJr3PortConfig.base;

std::uint32_t at(unsigned reg) {
    return kBase + kLane.offset_of(reg);
}

// A JR3-like stream: channel in the top nibble, a changing value below.
std::vector<std::uint16_t> frames(unsigned count) {
    std::vector<std::uint16_t> words;
    for (unsigned i = 0; i < count; ++i) {
        words.push_back(static_cast<std::uint16_t>((i % 8) << 12 | (i * 37) % 0x1000));
    }
    return words;
}

template <typename Port>
struct Reader {
    Port* port;
    std::vector<std::uint16_t> words;
    int calls = 0;

    static void on_word(void* context) {
        auto* self = static_cast<Reader*>(context);
        ++self->calls;
        std::uint16_t word = 0;
        if (self->port->read_word(word) == Status::kOk) {
            self->words.push_back(word);
        }
    }
};

class Jr3PortTest : public ::testing::Test {
  protected:
    Jr3PortTest() { bus_.map(kBase, kWindowSize, pit_); }

    devices::ModelBus bus_;
    devices::Mc68230Model pit_;
};

TEST_F(Jr3PortTest, InitSetsMode1InputsVectorAndInterlockedHandshakeLast) {
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    Mc68230Jr3Port port(recorder, cage::kJr3PortConfig);
    ASSERT_EQ(port.init(), Status::kOk);
    const std::vector<devices::Access> expected = {
        write_access(AccessSize::kByte, at(reg::kPgcr), kPgcrMode16Bit),
        write_access(AccessSize::kByte, at(reg::kPsrr), kPsrrPirqPiack),
        write_access(AccessSize::kByte, at(reg::kPaddr), 0),
        write_access(AccessSize::kByte, at(reg::kPbddr), 0),
        write_access(AccessSize::kByte, at(reg::kPivr), kJr3PortVector),
        write_access(AccessSize::kByte, at(kJr3HandshakeControl),
                     kPcrSubmode00 | kPcrH2Interlocked | kPcrH1ServiceRequest),
        write_access(AccessSize::kByte, at(reg::kPgcr), kPgcrMode16Bit | kJr3HandshakeEnable),
    };
    EXPECT_EQ(recorder.log(), expected);
    EXPECT_EQ(pit_.port_vector(), kJr3PortVector);
    EXPECT_TRUE(pit_.h2_ready());
}

TEST_F(Jr3PortTest, ReadChecksStatusThenTakesHighThenLowByte) {
    Mc68230Jr3Port setup(bus_, cage::kJr3PortConfig);
    ASSERT_EQ(setup.init(), Status::kOk);
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    Mc68230Jr3Port port(recorder, cage::kJr3PortConfig);

    std::uint16_t word = 0;
    EXPECT_EQ(port.read_word(word), Status::kNotReady);
    ASSERT_EQ(recorder.log().size(), 1u);

    pit_.push_word(0xA5C3);
    pit_.advance(1);
    ASSERT_TRUE(pit_.port_irq_asserted());
    recorder.clear();
    ASSERT_EQ(port.read_word(word), Status::kOk);
    EXPECT_EQ(word, 0xA5C3);
    const std::vector<devices::Access> expected = {
        read_access(AccessSize::kByte, at(reg::kPsr), kPsrH1s),
        read_access(AccessSize::kByte, at(reg::kPadr), 0xA5),
        read_access(AccessSize::kByte, at(reg::kPbdr), 0xC3),
    };
    EXPECT_EQ(recorder.log(), expected);
    EXPECT_FALSE(pit_.port_irq_asserted());
    EXPECT_EQ(port.read_word(word), Status::kNotReady);
}

TEST_F(Jr3PortTest, WordsArriveInOrderAndNoneIsLostWhenReadOnEachInterrupt) {
    Mc68230Jr3Port port(bus_, cage::kJr3PortConfig);
    Reader<Mc68230Jr3Port<devices::ModelBus>> reader{&port, {}};
    ASSERT_EQ(port.on_word(&decltype(reader)::on_word, &reader), Status::kOk);
    ASSERT_EQ(port.init(), Status::kOk);

    const std::vector<std::uint16_t> sent = frames(200);
    for (std::uint16_t w : sent) {
        pit_.push_word(w);
    }
    pit_.set_word_interval(7);
    for (int step = 0; step < 10'000 && reader.words.size() < sent.size(); ++step) {
        pit_.advance(3);
        if (pit_.port_irq_asserted()) {
            port.handle_interrupt();
        }
    }
    EXPECT_EQ(reader.words, sent);
    EXPECT_EQ(reader.calls, static_cast<int>(sent.size()));
    EXPECT_EQ(pit_.words_taken(), sent.size());
}

TEST_F(Jr3PortTest, HandshakeHoldsTheSenderUntilTheWordIsTaken) {
    Mc68230Jr3Port port(bus_, cage::kJr3PortConfig);
    ASSERT_EQ(port.init(), Status::kOk);
    for (std::uint16_t w : {0x1111, 0x2222, 0x3333}) {
        pit_.push_word(w);
    }
    pit_.advance(1000);  // a slow reader: the latch holds the first word, H2 says busy
    EXPECT_FALSE(pit_.h2_ready());
    EXPECT_EQ(pit_.words_waiting(), 2u);
    std::uint16_t word = 0;
    ASSERT_EQ(port.read_word(word), Status::kOk);
    EXPECT_EQ(word, 0x1111);
    EXPECT_TRUE(pit_.h2_ready());
    pit_.advance(1);
    ASSERT_EQ(port.read_word(word), Status::kOk);
    EXPECT_EQ(word, 0x2222);
}

TEST_F(Jr3PortTest, ShutdownStopsTheHandshakeAndThePortInterrupt) {
    Mc68230Jr3Port port(bus_, cage::kJr3PortConfig);
    ASSERT_EQ(port.init(), Status::kOk);
    ASSERT_EQ(port.shutdown(), Status::kOk);
    pit_.push_word(0x1234);
    pit_.advance(100);
    EXPECT_FALSE(pit_.port_irq_asserted());
    EXPECT_EQ(pit_.words_waiting(), 1u);  // the sender is no longer strobed in
}

TEST_F(Jr3PortTest, NoStrobesBeforeInitAndUnhandledWordsAreDroppedNotStuck) {
    Mc68230Jr3Port port(bus_, cage::kJr3PortConfig);
    pit_.push_word(0x4242);
    pit_.advance(10);
    EXPECT_FALSE(pit_.port_irq_asserted());  // handshake not yet enabled
    ASSERT_EQ(port.init(), Status::kOk);
    pit_.advance(1);
    ASSERT_TRUE(pit_.port_irq_asserted());
    port.handle_interrupt();
    EXPECT_FALSE(pit_.port_irq_asserted());
    EXPECT_EQ(port.dropped(), 1u);
}

TEST_F(Jr3PortTest, AbsentBoardIsABusError) {
    devices::ModelBus empty;
    Mc68230Jr3Port port(empty, cage::kJr3PortConfig);
    std::uint16_t word = 0;
    EXPECT_EQ(port.init(), Status::kBusError);
    EXPECT_EQ(port.read_word(word), Status::kBusError);
}

}  // namespace
}  // namespace mitpar::board::mvme340

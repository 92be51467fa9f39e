#include "board/whedco_encoder/encoder_card.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "board/cage/cage_table.hpp"
#include "host_sim/devices/model_bus.hpp"
#include "host_sim/devices/recording_bus.hpp"
#include "host_sim/devices/whedco_encoder_model.hpp"

namespace mitpar::board::whedco {
namespace {

using devices::AccessSize;
using devices::read_access;
using devices::write_access;
using hal::Status;

const Config kCard = cage::encoder_card_config(1);

std::uint32_t at(unsigned channel, unsigned reg) {
    return kCard.base + kLane.offset_of(channel * reg::kPerChannel + reg);
}

class EncoderCardTest : public ::testing::Test {
  protected:
    EncoderCardTest() { bus_.map(kCard.base, kWindowSize, card_); }

    devices::ModelBus bus_;
    devices::WhedcoEncoderModel card_;
};

TEST_F(EncoderCardTest, InitResetsEnablesAndSetsX4OnBothChannels) {
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    WhedcoEncoderCard encoders(recorder, kCard);
    ASSERT_EQ(encoders.init(), Status::kOk);
    std::vector<devices::Access> expected;
    for (unsigned channel = 0; channel < kChannelsPerCard; ++channel) {
        for (std::uint8_t value :
             {std::uint8_t{kSelectMcr | kMcrMasterReset},
              std::uint8_t{kSelectIcr | kIcrEnableInputs}, std::uint8_t{kSelectQr | kQrX4}}) {
            expected.push_back(write_access(AccessSize::kByte, at(channel, reg::kControl), value));
        }
    }
    EXPECT_EQ(recorder.log(), expected);
    EXPECT_EQ(card_.quadrature_mode(0), kQrX4);
    EXPECT_EQ(card_.quadrature_mode(1), kQrX4);
}

TEST_F(EncoderCardTest, ReadLatchesThenTakesFourBytesLeastSignificantFirst) {
    WhedcoEncoderCard setup(bus_, kCard);
    ASSERT_EQ(setup.init(), Status::kOk);
    card_.set_position(1, 0x12345678);

    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    WhedcoEncoderCard encoders(recorder, kCard);
    std::int32_t counts = 0;
    ASSERT_EQ(encoders.read(1, counts), Status::kOk);
    const std::vector<devices::Access> expected = {
        write_access(AccessSize::kByte, at(1, reg::kControl),
                     kSelectMcr | kMcrResetPointer | kMcrLatchCounter),
        read_access(AccessSize::kByte, at(1, reg::kData), 0x78),
        read_access(AccessSize::kByte, at(1, reg::kData), 0x56),
        read_access(AccessSize::kByte, at(1, reg::kData), 0x34),
        read_access(AccessSize::kByte, at(1, reg::kData), 0x12),
    };
    EXPECT_EQ(recorder.log(), expected);
    EXPECT_EQ(counts, 0x12345678);
}

TEST_F(EncoderCardTest, PresetLoadsThePresetRegisterAndTransfersIt) {
    WhedcoEncoderCard setup(bus_, kCard);
    ASSERT_EQ(setup.init(), Status::kOk);
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    WhedcoEncoderCard encoders(recorder, kCard);
    ASSERT_EQ(encoders.preset(0, -2), Status::kOk);
    const std::vector<devices::Access> expected = {
        write_access(AccessSize::kByte, at(0, reg::kControl), kSelectMcr | kMcrResetPointer),
        write_access(AccessSize::kByte, at(0, reg::kData), 0xFE),
        write_access(AccessSize::kByte, at(0, reg::kData), 0xFF),
        write_access(AccessSize::kByte, at(0, reg::kData), 0xFF),
        write_access(AccessSize::kByte, at(0, reg::kData), 0xFF),
        write_access(AccessSize::kByte, at(0, reg::kControl), kSelectMcr | kMcrLoadPreset),
    };
    EXPECT_EQ(recorder.log(), expected);
    EXPECT_EQ(card_.counter(0), -2);

    card_.set_position(0, 52);  // motion after a preset counts from the preset
    std::int32_t counts = 0;
    ASSERT_EQ(encoders.read(0, counts), Status::kOk);
    EXPECT_EQ(counts, 50);
}

TEST_F(EncoderCardTest, QuadratureModeScalesCountsAndChannelsAreIndependent) {
    struct Case {
        std::uint8_t mode;
        std::int64_t edges;
        std::int32_t counts;
    };
    for (const Case& c : {Case{kQrX4, -4001, -4001}, Case{kQrX2, -4001, -2001},
                          Case{kQrX1, -4001, -1001}, Case{kQrX1, 4003, 1000}}) {
        devices::WhedcoEncoderModel card;
        devices::ModelBus bus;
        bus.map(kCard.base, kWindowSize, card);
        WhedcoEncoderCard encoders(bus, Config{kCard.base, c.mode});
        ASSERT_EQ(encoders.init(), Status::kOk);
        card.set_position(0, c.edges);
        std::int32_t counts = 0;
        ASSERT_EQ(encoders.read(0, counts), Status::kOk);
        EXPECT_EQ(counts, c.counts) << "mode " << int{c.mode} << " edges " << c.edges;
        ASSERT_EQ(encoders.read(1, counts), Status::kOk);
        EXPECT_EQ(counts, 0);
    }
}

// A bus that moves the encoder in the middle of a read, between the latch bytes.
class MovingBus {
  public:
    MovingBus(devices::ModelBus& inner, std::function<void()> on_second_read)
        : inner_(inner), on_second_read_(std::move(on_second_read)) {}
    std::uint8_t read8(std::uint32_t a) {
        if (++reads_ == 2) {
            on_second_read_();
        }
        return inner_.read8(a);
    }
    std::uint16_t read16(std::uint32_t a) { return inner_.read16(a); }
    std::uint32_t read32(std::uint32_t a) { return inner_.read32(a); }
    void write8(std::uint32_t a, std::uint8_t v) { inner_.write8(a, v); }
    void write16(std::uint32_t a, std::uint16_t v) { inner_.write16(a, v); }
    void write32(std::uint32_t a, std::uint32_t v) { inner_.write32(a, v); }
    bool take_bus_error() { return inner_.take_bus_error(); }

  private:
    devices::ModelBus& inner_;
    std::function<void()> on_second_read_;
    int reads_ = 0;
};

TEST_F(EncoderCardTest, MotionDuringTheByteReadsCannotTearTheValue) {
    WhedcoEncoderCard setup(bus_, kCard);
    ASSERT_EQ(setup.init(), Status::kOk);
    card_.set_position(0, 0xFF);  // about to carry into the second byte
    MovingBus moving(bus_, [this] { card_.set_position(0, 0x100); });
    WhedcoEncoderCard encoders(moving, kCard);
    std::int32_t counts = 0;
    ASSERT_EQ(encoders.read(0, counts), Status::kOk);
    EXPECT_EQ(counts, 0xFF);
    ASSERT_EQ(encoders.read(0, counts), Status::kOk);
    EXPECT_EQ(counts, 0x100);
}

TEST_F(EncoderCardTest, BadChannelAndAbsentCard) {
    WhedcoEncoderCard encoders(bus_, kCard);
    std::int32_t counts = 0;
    EXPECT_EQ(encoders.read(kChannelsPerCard, counts), Status::kInvalidArgument);
    EXPECT_EQ(encoders.preset(kChannelsPerCard, 0), Status::kInvalidArgument);
    EXPECT_EQ(encoders.channel_count(), kChannelsPerCard);
    WhedcoEncoderCard absent(bus_, cage::encoder_card_config(0));
    EXPECT_EQ(absent.read(0, counts), Status::kBusError);
    EXPECT_EQ(absent.preset(0, 0), Status::kBusError);
}

}  // namespace
}  // namespace mitpar::board::whedco

#include "board/dt1401/analog_input.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "board/cage/cage_table.hpp"
#include "host_sim/devices/dt1401_model.hpp"
#include "host_sim/devices/model_bus.hpp"
#include "host_sim/devices/recording_bus.hpp"

namespace mitpar::board::dt1401 {
namespace {

using devices::AccessSize;
using devices::read_access;
using devices::write_access;
using hal::Status;

constexpr std::uint32_t kBase = cage::kDt1401Config.base;
constexpr double kVoltsPerCount = (kMaxVolts - kMinVolts) / 4096.0;

class AnalogInputTest : public ::testing::Test {
  protected:
    explicit AnalogInputTest(std::uint64_t conversion_ticks = 2) : adc_(conversion_ticks) {
        bus_.map(kBase, kWindowSize, adc_);
        bus_.set_ticks_per_access(1);  // the converter runs while the CPU polls
    }

    devices::ModelBus bus_;
    devices::Dt1401Model adc_;
};

TEST_F(AnalogInputTest, ReadSelectsChannelAndGainPollsUntilDoneThenReadsData) {
    adc_.set_input_volts(3, 1.25);
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    Dt1401AnalogInput adc(recorder, cage::kDt1401Config);
    std::int16_t counts = 0;
    ASSERT_EQ(adc.read(3, 4, counts), Status::kOk);

    // 1.25 V x 4 = 5 V = a quarter of the 20 V span above zero.
    const std::int16_t expected_counts = 1024;
    const std::uint16_t gain_code_for_4 = 2;
    const std::vector<devices::Access> expected = {
        write_access(AccessSize::kWord, kBase + reg::kAdcChannelGain,
                     gain_code_for_4 << kGainShift | 3),
        read_access(AccessSize::kWord, kBase + reg::kAdcStatus, kStatusBusy),
        read_access(AccessSize::kWord, kBase + reg::kAdcStatus, kStatusDone),
        read_access(AccessSize::kWord, kBase + reg::kAdcData,
                    from_signed12(expected_counts, kCoding)),
    };
    EXPECT_EQ(recorder.log(), expected);
    EXPECT_EQ(counts, expected_counts);
}

TEST_F(AnalogInputTest, ConvertsEachChannelWithItsGainAndClipsAtFullScale) {
    Dt1401AnalogInput adc(bus_, cage::kDt1401Config);
    ASSERT_EQ(adc.init(), Status::kOk);
    for (unsigned channel = 0; channel < kAdcChannels; ++channel) {
        adc_.set_input_volts(channel, -0.5 + 0.1 * channel);
    }
    for (unsigned channel = 0; channel < kAdcChannels; ++channel) {
        for (unsigned gain : kGains) {
            std::int16_t counts = 0;
            ASSERT_EQ(adc.read(channel, gain, counts), Status::kOk);
            const double volts = (-0.5 + 0.1 * channel) * gain;
            EXPECT_NEAR(counts * kVoltsPerCount, volts, kVoltsPerCount)
                << "channel " << channel << " gain " << gain;
        }
    }
    adc_.set_input_volts(0, 9.0);
    std::int16_t counts = 0;
    ASSERT_EQ(adc.read(0, 8, counts), Status::kOk);
    EXPECT_EQ(counts, kCounts12Max);
    adc_.set_input_volts(0, -9.0);
    ASSERT_EQ(adc.read(0, 2, counts), Status::kOk);
    EXPECT_EQ(counts, kCounts12Min);
}

TEST_F(AnalogInputTest, ConverterThatNeverFinishesTimesOutAfterThePollLimit) {
    adc_.set_stuck(true);
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    Dt1401AnalogInput adc(recorder, cage::kDt1401Config);
    std::int16_t counts = 77;
    EXPECT_EQ(adc.read(1, 1, counts), Status::kTimeout);
    EXPECT_EQ(counts, 77);
    ASSERT_EQ(recorder.log().size(), 1 + cage::kDt1401Config.conversion_poll_limit);
    for (std::size_t i = 1; i < recorder.log().size(); ++i) {
        EXPECT_EQ(recorder.log()[i].address, kBase + reg::kAdcStatus);
    }
}

TEST_F(AnalogInputTest, ConverterErrorIsClearedAndReportedWithoutUsingTheData) {
    adc_.inject_error();
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    Dt1401AnalogInput adc(recorder, cage::kDt1401Config);
    std::int16_t counts = 77;
    EXPECT_EQ(adc.read(1, 1, counts), Status::kCorrupt);
    EXPECT_EQ(counts, 77);
    EXPECT_EQ(recorder.log().back(),
              write_access(AccessSize::kWord, kBase + reg::kAdcStatus, kControlClearError));
    EXPECT_EQ(adc.read(1, 1, counts), Status::kOk);  // the next conversion is clean
}

TEST_F(AnalogInputTest, AbsentBoardIsABusErrorWithoutPolling) {
    Config elsewhere = cage::kDt1401Config;
    elsewhere.base = kBase + 0x1000;
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    Dt1401AnalogInput adc(recorder, elsewhere);
    std::int16_t counts = 0;
    EXPECT_EQ(adc.read(0, 1, counts), Status::kBusError);
    EXPECT_EQ(recorder.log().size(), 1u);
}

TEST_F(AnalogInputTest, BadChannelOrGainTouchesNoRegister) {
    devices::RecordingBus<devices::ModelBus> recorder(bus_);
    Dt1401AnalogInput adc(recorder, cage::kDt1401Config);
    std::int16_t counts = 0;
    EXPECT_EQ(adc.read(kAdcChannels, 1, counts), Status::kInvalidArgument);
    EXPECT_EQ(adc.read(0, 3, counts), Status::kInvalidArgument);
    EXPECT_TRUE(recorder.log().empty());
    EXPECT_EQ(adc.channel_count(), kAdcChannels);
    EXPECT_EQ(adc.range().bits, 12u);
}

}  // namespace
}  // namespace mitpar::board::dt1401

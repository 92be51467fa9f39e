#include "host_sim/devices/mc68230_model.hpp"

#include <gtest/gtest.h>

#include "board/mvme340/board_table.hpp"
#include "host_sim/devices/model_bus.hpp"

namespace mitpar::devices {
namespace {

namespace pit = board::mvme340;

constexpr std::uint32_t kBase = 0x1000;

class Mc68230ModelTest : public ::testing::Test {
  protected:
    Mc68230ModelTest() { bus_.map(kBase, pit::kWindowSize, model_); }
    std::uint8_t get(unsigned reg) { return bus_.read8(kBase + pit::kLane.offset_of(reg)); }
    void set(unsigned reg, std::uint8_t v) { bus_.write8(kBase + pit::kLane.offset_of(reg), v); }
    std::uint32_t counter() {
        return std::uint32_t{get(pit::reg::kCntrh)} << 16 |
               std::uint32_t{get(pit::reg::kCntrm)} << 8 | get(pit::reg::kCntrl);
    }

    ModelBus bus_;
    Mc68230Model model_;
};

TEST_F(Mc68230ModelTest, ResetValuesAndReadOnlyBitsFollowTheDataSheet) {
    EXPECT_EQ(get(pit::reg::kPivr), pit::kResetVector);
    EXPECT_EQ(get(pit::reg::kTivr), pit::kResetVector);
    EXPECT_EQ(get(pit::reg::kTcr), 0);
    set(pit::reg::kPivr, 0x4F);
    EXPECT_EQ(get(pit::reg::kPivr), 0x4C);  // low two bits are the source at PIACK
    set(pit::reg::kPsrr, 0xFF);
    EXPECT_EQ(get(pit::reg::kPsrr), 0x7F);
    set(pit::reg::kTcr, 0xFE);
    EXPECT_EQ(get(pit::reg::kTcr), 0xF6);  // bit 3 unused
}

TEST_F(Mc68230ModelTest, RegistersSitOnTheOddByteLane) {
    set(pit::reg::kTivr, 0x55);
    EXPECT_EQ(bus_.read16(kBase + 2 * pit::reg::kTivr), 0xFF55);
    bus_.write16(kBase + 2 * pit::reg::kPivr, 0x0040);
    EXPECT_EQ(get(pit::reg::kPivr), 0x40);
    EXPECT_FALSE(bus_.take_bus_error());
}

TEST_F(Mc68230ModelTest, CounterLoadsCprThenCountsDownThroughThePrescaler) {
    set(pit::reg::kCprl, 10);
    set(pit::reg::kTcr, pit::kTcrToutVectored | pit::kTcrEnable);
    model_.advance(pit::kPrescaler);  // first clock loads CPR
    EXPECT_EQ(counter(), 10u);
    model_.advance(pit::kPrescaler * 3 + pit::kPrescaler - 1);
    EXPECT_EQ(counter(), 7u);
    model_.advance(1);
    EXPECT_EQ(counter(), 6u);
    set(pit::reg::kTsr, 0xFE);  // only a 1 in bit 0 clears
    model_.advance(pit::kPrescaler * 6);
    EXPECT_TRUE(model_.timer_irq_asserted());
    set(pit::reg::kTsr, 0xFE);
    EXPECT_TRUE(model_.timer_irq_asserted());
    set(pit::reg::kTsr, pit::kTsrZeroDetect);
    EXPECT_FALSE(model_.timer_irq_asserted());
}

TEST_F(Mc68230ModelTest, RollOverModeKeepsCountingBelowZero) {
    set(pit::reg::kCprl, 2);
    set(pit::reg::kTcr, pit::kTcrToutAutovectored | pit::kTcrRollOver | pit::kTcrEnable);
    model_.advance(pit::kPrescaler * 4);  // load, 1, 0 (zero detect), roll over
    EXPECT_EQ(counter(), pit::kCounterMax);
    EXPECT_TRUE(model_.timer_irq_asserted());
    EXPECT_FALSE(model_.timer_vectored());
}

TEST_F(Mc68230ModelTest, TimerIrqNeedsTheToutInterruptModeAndTinModesDoNotCount) {
    set(pit::reg::kCprl, 1);
    set(pit::reg::kTcr, pit::kTcrEnable);  // TOUT as port C: zero detect, no request
    model_.advance(pit::kPrescaler * 2);
    EXPECT_EQ(model_.zero_detects(), 1u);
    EXPECT_FALSE(model_.timer_irq_asserted());

    Mc68230Model tin_clocked;
    ModelBus bus;
    bus.map(0, pit::kWindowSize, tin_clocked);
    bus.write8(pit::kLane.offset_of(pit::reg::kCprl), 1);
    bus.write8(pit::kLane.offset_of(pit::reg::kTcr), 0x06 | pit::kTcrEnable);
    tin_clocked.advance(pit::kPrescaler * 100);
    EXPECT_EQ(tin_clocked.zero_detects(), 0u);
}

}  // namespace
}  // namespace mitpar::devices

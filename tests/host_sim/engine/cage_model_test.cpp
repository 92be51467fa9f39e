// The cage: every CPU's address map, and the real drivers on the device models.
#include "host_sim/engine/cage_model.hpp"

#include <gtest/gtest.h>

#include "board/cage/cage_table.hpp"
#include "board/ironics_iv3201a/dpram_window.hpp"
#include "board/mvme340/board_table.hpp"
#include "host_sim/plant/presets.hpp"
#include "tests/host_sim/engine/dummy_images.hpp"
#include "tests/host_sim/engine/engine_fixture.hpp"

namespace mitpar::engine {
namespace {

using hal::BoardId;
namespace iv = board::iv3201a;

TEST(CageModel, EachCpuSeesItsOwnDpramLocallyAndEveryDpramOverVme) {
    CageModel cage(plant::preset("coke_can"), 1);
    cage.force_io().own_dpram.store(5, 0xA1B2C3D4);
    const std::uint32_t vme = board::cage::peer_dpram_window(BoardId::kForceIo).base + 5 * 4;
    EXPECT_EQ(cage.bus(BoardId::kServo).read32(vme), 0xA1B2C3D4u);
    EXPECT_EQ(cage.bus(BoardId::kLearner).read16(vme + 2), 0xC3D4u);  // big-endian lanes
    EXPECT_EQ(cage.bus(BoardId::kForceIo).read32(iv::local_dpram_window().base + 5 * 4),
              0xA1B2C3D4u);
    EXPECT_EQ(cage.bus(BoardId::kServo).read32(iv::local_dpram_window().base + 5 * 4), 0u);
    cage.bus(BoardId::kServo).write8(vme + 3, 0x00);
    EXPECT_EQ(cage.servo().peer_dpram[hal::index_of(BoardId::kForceIo)].load(5), 0xA1B2C300u);
    EXPECT_FALSE(cage.bus(BoardId::kServo).take_bus_error());
}

TEST(CageModel, MemoryBoardIsSharedByAllAndUnmappedAddressesAreBusErrors) {
    CageModel cage(plant::preset("coke_can"), 1);
    EXPECT_EQ(cage.learner().memory_board.word_count, board::cage::kMemoryBoardSize / 4);
    cage.learner().memory_board.store(1000, 42);
    EXPECT_EQ(cage.servo().memory_board.load(1000), 42u);
    EXPECT_EQ(cage.bus(BoardId::kForceIo)
                  .read32(board::cage::local_a24(board::cage::kMemoryBoardA24Base) + 4000),
              42u);
    cage.bus(BoardId::kLearner).read16(board::cage::local_a16(0x7000));  // nothing jumpered there
    EXPECT_TRUE(cage.bus(BoardId::kLearner).take_bus_error());
}

TEST(CageModel, DriversAreInitialisedOnTheModels) {
    CageModel cage(plant::preset("coke_can"), 1);
    for (unsigned card = 0; card < board::whedco::kCards; ++card) {
        EXPECT_EQ(cage.whedco(card).quadrature_mode(0), board::whedco::kQrX4);
    }
    EXPECT_EQ(cage.dt1401().direction(), board::cage::kDt1401OutputLines);
    EXPECT_EQ(cage.dt1401().driven_lines(), 0);  // amplifiers off until an image enables them
    EXPECT_TRUE(cage.mailbox(BoardId::kLearner).irq_level() == iv::irq_level::kMailbox);
    EXPECT_TRUE(cage.console(BoardId::kServo).transmitter_enabled());
}

// The servo board's init sequence (board/cage/servo_drivers.hpp) runs on the host as on
// the board, the IV-3273 bus time-out included: its timer enabled with the period the
// driver chose for the servo's 64 us request, nothing latched yet.
TEST(CageModel, TheServoBoardsInitSequenceEnablesTheBusTimeout) {
    CageModel cage(plant::preset("coke_can"), 1);
    const devices::Iv3273Model& controller = cage.system_controller();
    EXPECT_TRUE(controller.timer_enabled());
    EXPECT_EQ(controller.timeout_period_us(), board::iv3273::kDefaultTimeoutUs);
    EXPECT_EQ(controller.timeout_count(), 0u);
    // Enabled, it latches the next cycle nobody answers, as on the board.
    cage.bus(BoardId::kServo).read16(board::cage::local_a16(0x7000));
    EXPECT_TRUE(cage.bus(BoardId::kServo).take_bus_error());
    EXPECT_EQ(controller.timeout_count(), 1u);
}

// The safe state is the driver set's too: amplifier enables off and every axis DAC at
// 0 V, whatever an image had written.
TEST(CageModel, TheServoBoardsSafeStateTurnsTheAmplifiersOffAndZeroesTheDacs) {
    CageModel cage(plant::preset("coke_can"), 1);
    ASSERT_EQ(cage.servo().amplifier_io.write_outputs(0x3F, 0x3F), hal::Status::kOk);
    for (const hal::AxisIo& axis : cage.servo().axes) {
        ASSERT_EQ(axis.dac->write(axis.dac_channel, 1500), hal::Status::kOk);
    }
    cage.servo_safe_state();
    EXPECT_EQ(cage.dt1401().driven_lines(), 0);
    for (const board::cage::AxisWiring& w : board::cage::kAxisWiring) {
        EXPECT_NEAR(cage.dt1406().volts(w.dac_channel), 0.0, 1e-9);
    }
}

TEST(CageModel, ForceIoDigitalIoReadsButCannotDriveTheServosEnables) {
    CageModel cage(plant::preset("coke_can"), 1);
    ASSERT_EQ(cage.servo().amplifier_io.write_outputs(0x3F, 0x3F), hal::Status::kOk);
    EXPECT_EQ(cage.force_io().digital_io.write_outputs(0x01, 0), hal::Status::kInvalidArgument);
    cage.dt1401().set_external_lines(0x0100);
    std::uint16_t levels = 0;
    ASSERT_EQ(cage.force_io().digital_io.read_inputs(levels), hal::Status::kOk);
    EXPECT_EQ(levels & 0x0100, 0x0100);
    EXPECT_EQ(cage.dt1401().driven_lines(), 0x3F);
}

TEST(CageModel, AmplifierEnableGatesTheDacIntoThePlant) {
    CageModel cage(plant::preset("coke_can"), 1);
    ASSERT_EQ(cage.servo().axes[0].dac->write(cage.servo().axes[0].dac_channel, 2000),
              hal::Status::kOk);  // ~9.8 V on X
    for (int i = 0; i < 50; ++i) {
        cage.step_plant(kMillisecond);
    }
    EXPECT_EQ(cage.plant().encoder_counts(hal::Axis::kX), 0);
    ASSERT_EQ(cage.servo().amplifier_io.write_outputs(0x01, 0x01), hal::Status::kOk);
    for (int i = 0; i < 50; ++i) {
        cage.step_plant(kMillisecond);
    }
    EXPECT_GT(cage.plant().encoder_counts(hal::Axis::kX), 100);
    std::int32_t counts = 0;
    ASSERT_EQ(cage.servo().axes[0].encoder->read(cage.servo().axes[0].encoder_channel, counts),
              hal::Status::kOk);
    EXPECT_EQ(counts, cage.plant().encoder_counts(hal::Axis::kX));
}

TEST(CageModel, PredictsTheTickTimerExactly) {
    CageModel cage(plant::preset("coke_can"), 1);
    EXPECT_EQ(cage.next_device_event(), kNever);
    ASSERT_EQ(cage.servo().tick.start(
                  1000, [](void*) {}, nullptr),
              hal::Status::kOk);
    EXPECT_EQ(cage.next_device_event(), kMillisecond);
    cage.advance_to(kMillisecond - 1);
    EXPECT_FALSE(cage.pit(board::cage::kServoTickPit).timer_irq_asserted());
    cage.advance_to(kMillisecond);
    EXPECT_TRUE(cage.pit(board::cage::kServoTickPit).timer_irq_asserted());
}

// The JR3 interface hands over each scan as fast as the port takes it: the port ISR takes
// the whole scan in the one interrupt at the plant step, and nothing else happens between.
TEST(Jr3Burst, EachScanIsTakenInOnePortInterruptAtThePlantStep) {
    SchedulerConfig config;
    config.keep_trace_events = true;
    test::Rig rig(1, config);
    test::DummyForceIo force_io{rig.cage.force_io()};
    ImageAdapter<test::DummyForceIo> runner =
        make_runner("force_io", force_io, rig.cage.force_io());
    rig.scheduler.attach(BoardId::kForceIo, runner);
    rig.scheduler.run_until(20 * kMillisecond);

    std::size_t port_route = 0;
    while (board::cage::kIrqRoutes[port_route].source != board::cage::IrqSource::kJr3Port) {
        ++port_route;
    }
    std::uint64_t port_interrupts = 0;
    for (const TraceEvent& e : rig.scheduler.trace().events()) {
        if (e.kind == TraceKind::kInterrupt && e.value == port_route) {
            ++port_interrupts;
            EXPECT_EQ(e.time % kMillisecond, 0u) << e;  // at a plant step
        }
    }
    EXPECT_EQ(port_interrupts, 20u);  // scans of the steps at 1, 2, ... 20 ms
    EXPECT_EQ(force_io.words(), 20u * kJr3WordsPerSample);
    EXPECT_EQ(force_io.samples(), 20u);
    EXPECT_EQ(force_io.bad_samples(), 0u);
}

}  // namespace
}  // namespace mitpar::engine

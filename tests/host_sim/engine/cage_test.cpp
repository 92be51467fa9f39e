// The cage: every CPU's address map, and the real drivers on the device models.
#include "host_sim/engine/cage.hpp"

#include <gtest/gtest.h>

#include "board/ironics_iv3201a/dpram_window.hpp"
#include "board/mvme340/board_table.hpp"
#include "host_sim/plant/presets.hpp"
#include "tests/host_sim/engine/dummy_images.hpp"
#include "tests/host_sim/engine/engine_fixture.hpp"

namespace mitpar::engine {
namespace {

using hal::BoardId;
namespace iv = board::iv3201a;

TEST(Cage, EachCpuSeesItsOwnDpramLocallyAndEveryDpramOverVme) {
    Cage cage(plant::preset("coke_can"), 1);
    cage.force_io().own_dpram.store(5, 0xA1B2C3D4);
    const std::uint32_t vme = iv::peer_dpram_window(BoardId::kForceIo).base + 5 * 4;
    EXPECT_EQ(cage.bus(BoardId::kServo).read32(vme), 0xA1B2C3D4u);
    EXPECT_EQ(cage.bus(BoardId::kLearner).read16(vme + 2), 0xC3D4u);  // big-endian lanes
    EXPECT_EQ(cage.bus(BoardId::kForceIo).read32(iv::local_dpram_window().base + 5 * 4),
              0xA1B2C3D4u);
    EXPECT_EQ(cage.bus(BoardId::kServo).read32(iv::local_dpram_window().base + 5 * 4), 0u);
    cage.bus(BoardId::kServo).write8(vme + 3, 0x00);
    EXPECT_EQ(cage.servo().peer_dpram[hal::index_of(BoardId::kForceIo)].load(5), 0xA1B2C300u);
    EXPECT_FALSE(cage.bus(BoardId::kServo).take_bus_error());
}

TEST(Cage, MemoryBoardIsSharedByAllAndUnmappedAddressesAreBusErrors) {
    Cage cage(plant::preset("coke_can"), 1);
    EXPECT_EQ(cage.learner().memory_board.word_count, cage::kMemoryBoardSize / 4);
    cage.learner().memory_board.store(1000, 42);
    EXPECT_EQ(cage.servo().memory_board.load(1000), 42u);
    EXPECT_EQ(cage.bus(BoardId::kForceIo).read32(iv::a24_local(cage::kMemoryBoardA24Base) + 4000),
              42u);
    cage.bus(BoardId::kLearner).read16(iv::a16_local(0x7000));  // nothing jumpered there
    EXPECT_TRUE(cage.bus(BoardId::kLearner).take_bus_error());
}

TEST(Cage, DriversAreInitialisedOnTheModels) {
    Cage cage(plant::preset("coke_can"), 1);
    for (unsigned card = 0; card < board::whedco::kCards; ++card) {
        EXPECT_EQ(cage.whedco(card).quadrature_mode(0), board::whedco::kQrX4);
    }
    EXPECT_EQ(cage.dt1401().direction(), board::dt1401::kOutputLines);
    EXPECT_EQ(cage.dt1401().driven_lines(), 0);  // amplifiers off until an image enables them
    EXPECT_TRUE(cage.mailbox(BoardId::kLearner).irq_level() == iv::irq_level::kMailbox);
    EXPECT_TRUE(cage.console(BoardId::kServo).transmitter_enabled());
}

TEST(Cage, ForceIoDigitalIoReadsButCannotDriveTheServosEnables) {
    Cage cage(plant::preset("coke_can"), 1);
    ASSERT_EQ(cage.servo().amplifier_io.write_outputs(0x3F, 0x3F), hal::Status::kOk);
    EXPECT_EQ(cage.force_io().digital_io.write_outputs(0x01, 0), hal::Status::kInvalidArgument);
    cage.dt1401().set_external_lines(0x0100);
    std::uint16_t levels = 0;
    ASSERT_EQ(cage.force_io().digital_io.read_inputs(levels), hal::Status::kOk);
    EXPECT_EQ(levels & 0x0100, 0x0100);
    EXPECT_EQ(cage.dt1401().driven_lines(), 0x3F);
}

TEST(Cage, AmplifierEnableGatesTheDacIntoThePlant) {
    Cage cage(plant::preset("coke_can"), 1);
    ASSERT_EQ(cage.servo().axis_dacs.write(0, 2000), hal::Status::kOk);  // ~9.8 V on X
    for (int i = 0; i < 50; ++i) {
        cage.step_plant(kMillisecond);
    }
    EXPECT_EQ(cage.plant().encoder_counts(plant::AxisId::kX), 0);
    ASSERT_EQ(cage.servo().amplifier_io.write_outputs(0x01, 0x01), hal::Status::kOk);
    for (int i = 0; i < 50; ++i) {
        cage.step_plant(kMillisecond);
    }
    EXPECT_GT(cage.plant().encoder_counts(plant::AxisId::kX), 100);
    std::int32_t counts = 0;
    ASSERT_EQ(cage.servo().encoders[0]->read(0, counts), hal::Status::kOk);
    EXPECT_EQ(counts, cage.plant().encoder_counts(plant::AxisId::kX));
}

TEST(Cage, PredictsTheTickTimerExactly) {
    Cage cage(plant::preset("coke_can"), 1);
    EXPECT_EQ(cage.next_device_event(), kNever);
    ASSERT_EQ(cage.servo().tick.start(
                  1000, [](void*) {}, nullptr),
              hal::Status::kOk);
    EXPECT_EQ(cage.next_device_event(), kMillisecond);
    cage.advance_to(kMillisecond - 1);
    EXPECT_FALSE(cage.pit(cage::kServoTickPit).timer_irq_asserted());
    cage.advance_to(kMillisecond);
    EXPECT_TRUE(cage.pit(cage::kServoTickPit).timer_irq_asserted());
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
    while (cage::kIrqRoutes[port_route].source != cage::IrqSource::kJr3Port) {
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

// Boot smoke test: each cross-built image, loaded from its S-records into the 68020
// harness as the monitor's LO would, starts from its entry point on its board of the
// host simulation's cage (the device models at the board tables' addresses,
// cage_devices.hpp). It prints its banner, builds its platform from the real drivers,
// runs its own services (the console answers `status` with the image's own report, the
// servo's tick interrupt runs the PD law with the 68881 context saved around it) and
// returns to the monitor on `exit`. Separate images check start-up on their own
// (boot_check) and the interrupt entries' 68881 context (isr_check).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "board/cage/cage_table.hpp"
#include "board/dt1401/board_table.hpp"
#include "board/dt1406/board_table.hpp"
#include "board/mvme340/board_table.hpp"
#include "firmware/protocol/cell_channels.hpp"
#include "firmware/protocol/messages.hpp"
#include "hal/messaging/shared_block.hpp"
#include "hal/messaging/topic.hpp"
#include "host_sim/engine/cage_model.hpp"
#include "host_sim/plant/presets.hpp"
#include "tests/firmware/cage_devices.hpp"
#include "toolchain/boot_harness/boot_harness.hpp"
#include "toolchain/srec/reader.hpp"

namespace mitpar {
namespace {

using hal::BoardId;
using toolchain::BootResult;
using toolchain::BootStop;
namespace msg = hal::messaging;

constexpr std::uint64_t kInstructionLimit = 20'000'000;
// A 16 MHz 68020 at about four clocks an instruction.
constexpr std::uint64_t kNsPerInstruction = 250;
constexpr std::uint64_t kInstructionsPerMs = 1'000'000 / kNsPerInstruction;

// Product images are built in firmware/, test images beside their tests.
std::filesystem::path image_path(const std::string& name) {
    const std::filesystem::path build(MITPAR_M68K_BUILD_DIR);
    if (name == "boot_check" || name == "isr_check") {
        return build / "tests/firmware" / name / (name + ".srec");
    }
    return build / "firmware" / (name + ".srec");
}

bool load_image(toolchain::BootHarness& harness, const std::string& name, std::uint32_t& entry) {
    const auto path = image_path(name);
    if (!std::filesystem::exists(path)) {
        ADD_FAILURE() << path << " is missing: cross-build the images first (./mitpar firmware)";
        return false;
    }
    const srec::Image image = srec::read_image_file(path.string());
    image.for_each_chunk([&](std::uint32_t address, std::span<const std::uint8_t> bytes) {
        harness.load(address, bytes);
    });
    entry = *image.entry();
    return true;
}

// The image alone on the harness (start-up tests: no devices).
BootResult boot(const std::string& name) {
    toolchain::BootHarness harness;
    std::uint32_t entry = 0;
    if (!load_image(harness, name, entry)) {
        return {};
    }
    return harness.run(entry, kInstructionLimit);
}

// Console lines typed at given instruction counts.
using Typing = std::vector<std::pair<std::uint64_t, std::string>>;

// A product image on its board of a cage; a test may add devices behavior by wrapping
// the cage's (what the board's CPU sees) in its own HarnessDevices.
class BoardRun {
  public:
    explicit BoardRun(BoardId board, engine::SimTime plant_dt = 0)
        : cage_(plant::preset("coke_can"), 1),
          devices_(cage_, board, kNsPerInstruction, plant_dt),
          harness_(test::CageDevices::layout()) {}

    BootResult run(const std::string& image, const Typing& typing,
                   toolchain::HarnessDevices* devices = nullptr) {
        harness_.attach_devices(devices != nullptr ? *devices : devices_,
                                test::CageDevices::windows());
        for (const auto& [at, line] : typing) {
            harness_.queue_console_input(line + "\r", at);
        }
        std::uint32_t entry = 0;
        if (!load_image(harness_, image, entry)) {
            return {};
        }
        return harness_.run(entry, kInstructionLimit);
    }

    engine::CageModel& cage() { return cage_; }
    test::CageDevices& devices() { return devices_; }
    toolchain::BootHarness& harness() { return harness_; }

  private:
    engine::CageModel cage_;
    test::CageDevices devices_;
    toolchain::BootHarness harness_;
};

struct ProductCase {
    const char* image;
    BoardId board;
    const char* status_answer;  // the start of the image's own `status` report
    const char* exit_answer;
};

class ProductImage : public ::testing::TestWithParam<ProductCase> {};

TEST_P(ProductImage, RunsItsServicesAnswersStatusAndReturnsToTheMonitorOnExit) {
    const ProductCase& c = GetParam();
    BoardRun run(c.board, engine::kMillisecond);
    const BootResult result =
        run.run(c.image, {{20 * kInstructionsPerMs, "status"}, {30 * kInstructionsPerMs, "exit"}});
    const std::string& console = result.console;
    EXPECT_EQ(result.stop, BootStop::kReturnedToMonitor) << console;
    EXPECT_NE(console.find(std::string("MITPAR ") + c.image + " image "), std::string::npos)
        << console;
    EXPECT_NE(console.find("68881: present"), std::string::npos) << console;
    EXPECT_NE(console.find("DPRAM window 0x000F0000-0x000FFFFF"), std::string::npos) << console;
    const std::string prompt = std::string(c.image) + "> ";
    const auto answer = console.find(c.status_answer);
    ASSERT_NE(answer, std::string::npos) << console;
    EXPECT_LT(console.find(prompt), answer) << console;  // the image's console asked first
    const auto bye = console.find(c.exit_answer, answer);
    ASSERT_NE(bye, std::string::npos) << console;
    EXPECT_NE(console.find("image finished (status 0); returning to the monitor", bye),
              std::string::npos)
        << console;
    EXPECT_EQ(result.exceptions_taken, 0u) << console;
    EXPECT_EQ(run.devices().bus_errors(), 0u);  // every register it used is in the cage map
    // It left nothing that could interrupt the monitor.
    EXPECT_FALSE(run.cage().mailbox(c.board).irq_asserted());
}

INSTANTIATE_TEST_SUITE_P(
    Images, ProductImage,
    ::testing::Values(ProductCase{"servo", BoardId::kServo, "servo disabled, amplifiers off, tick ",
                                  "amplifiers off; back to the monitor"},
                      ProductCase{"force_io", BoardId::kForceIo, "force_io: JR3 connected",
                                  "back to the monitor"},
                      ProductCase{"learner", BoardId::kLearner, "state: idle",
                                  "back to the monitor"}),
    [](const auto& param_info) { return std::string(param_info.param.image); });

// The servo's tick count in its `status` answers, in order.
std::vector<unsigned long> reported_ticks(const std::string& console) {
    std::vector<unsigned long> ticks;
    const std::string marker = ", tick ";
    for (auto at = console.find(marker); at != std::string::npos;
         at = console.find(marker, at + 1)) {
        ticks.push_back(std::stoul(console.substr(at + marker.size())));
    }
    return ticks;
}

TEST(ServoImage, TickInterruptRunsThePdLawWithoutThe68881) {
    BoardRun run(BoardId::kServo, engine::kMillisecond);
    const BootResult result = run.run("servo", {{20 * kInstructionsPerMs, "status"},
                                                {40 * kInstructionsPerMs, "status"},
                                                {50 * kInstructionsPerMs, "exit"}});
    ASSERT_EQ(result.stop, BootStop::kReturnedToMonitor) << result.console;
    // The tick runs on between the two answers (the first may come before its first tick).
    const std::vector<unsigned long> ticks = reported_ticks(result.console);
    ASSERT_EQ(ticks.size(), 2u) << result.console;
    EXPECT_GT(ticks[1], ticks[0]);
    const devices::Mc68230Model& timer = run.cage().pit(board::cage::kServoTickPit);
    namespace pit = board::mvme340;
    EXPECT_EQ((timer.preload() + pit::kClocksBeyondCpr) * pit::kPrescaler * 1'000'000ULL /
                  pit::kPitClockHz,
              1000u);  // the 1 kHz tick the servo asks for
    const std::uint64_t expiries = timer.zero_detects();
    EXPECT_GE(expiries, ticks[1]);
    // Every tick came through the integer entry (the tick keeps off the 68881:
    // firmware/servo/servo_controller.hpp), no FSAVE or FRESTORE, and the mailbox (the
    // other servo interrupt) was never rung.
    EXPECT_EQ(result.interrupts_taken, expiries);
    EXPECT_EQ(result.fsaves, 0u);
    EXPECT_EQ(result.frestores, 0u);
    // `exit` stopped the timer.
    EXPECT_EQ(timer.clocks_to_zero_detect(), devices::Mc68230Model::kNever);
}

// The learner, as far as the servo sees it: a heartbeat in the servo's block every 10 ms.
// Optionally an unexpected interrupt (a vector nobody installed) at a given instruction.
// It notes what the console held when the amplifier enables went off.
class LearnerStandIn final : public toolchain::HarnessDevices {
  public:
    LearnerStandIn(BoardRun& run, std::optional<std::uint64_t> unexpected_at = std::nullopt)
        : run_(run), unexpected_at_(unexpected_at) {}

    std::uint32_t read(std::uint32_t address, unsigned size) override {
        return run_.devices().read(address, size);
    }
    void write(std::uint32_t address, unsigned size, std::uint32_t value) override {
        const bool were_on = amplifiers_on();
        run_.devices().write(address, size, value);
        if (were_on && !amplifiers_on()) {
            console_when_off_ = run_.harness().console();
        }
    }
    toolchain::InterruptRequest poll(std::uint64_t instructions) override {
        const toolchain::InterruptRequest cage = run_.devices().poll(instructions);
        const engine::SimTime now = run_.cage().now();
        if (now >= next_beat_) {
            next_beat_ = now + 10 * engine::kMillisecond;
            beat();
        }
        if (unexpected_at_ && instructions >= *unexpected_at_ && cage.level < kUnexpectedLevel) {
            return {kUnexpectedLevel, kUnexpectedVector};
        }
        return cage;
    }

    bool amplifiers_on() {
        return (run_.cage().dt1401().driven_lines() & board::cage::all_amplifier_enables()) != 0;
    }
    const std::optional<std::string>& console_when_off() const { return console_when_off_; }

    static constexpr unsigned kUnexpectedLevel = 3;
    static constexpr std::uint8_t kUnexpectedVector = 0x60;  // user vector 96

  private:
    void beat() {
        if (!attached_) {
            msg::SharedBlock block;
            hal::SharedWindow channel;
            if (!block.attach(run_.cage().dpram(BoardId::kServo).window()).ok() ||
                !block.channel(protocol::kLearnerHeartbeat, msg::ChannelKind::kTopic, channel)
                     .ok() ||
                writer_.attach(channel) != hal::Status::kOk) {
                return;  // the servo has not formatted its block yet
            }
            attached_ = true;
        }
        msg::Message wire;
        protocol::encode(
            protocol::Heartbeat{BoardId::kLearner, ++beats_, protocol::kHeartbeatRunning}, wire);
        ASSERT_EQ(writer_.publish(wire.type, wire.payload, wire.length), hal::Status::kOk);
    }

    BoardRun& run_;
    std::optional<std::uint64_t> unexpected_at_;
    msg::TopicWriter writer_;
    bool attached_ = false;
    std::uint32_t beats_ = 0;
    engine::SimTime next_beat_ = 0;
    std::optional<std::string> console_when_off_;
};

double largest_dac_volts(engine::CageModel& cage) {
    double largest = 0.0;
    for (unsigned channel = 0; channel < board::dt1406::kChannels; ++channel) {
        largest = std::max(largest, std::abs(cage.dt1406().volts(channel)));
    }
    return largest;
}

TEST(ServoImage, AmplifiersComeOnWithTheHeartbeatAndExitTurnsThemOffFirst) {
    BoardRun run(BoardId::kServo, engine::kMillisecond);
    LearnerStandIn learner(run);
    const BootResult result =
        run.run("servo", {{60 * kInstructionsPerMs, "status"}, {70 * kInstructionsPerMs, "exit"}},
                &learner);
    ASSERT_EQ(result.stop, BootStop::kReturnedToMonitor) << result.console;
    EXPECT_NE(result.console.find("servo running, amplifiers on, tick "), std::string::npos)
        << result.console;
    EXPECT_FALSE(learner.amplifiers_on());
    EXPECT_EQ(largest_dac_volts(run.cage()), 0.0);
    ASSERT_TRUE(learner.console_when_off().has_value());
    EXPECT_EQ(learner.console_when_off()->find("image finished"), std::string::npos);
}

TEST(ServoImage, UnexpectedInterruptTurnsTheAmplifiersOffBeforeTheReport) {
    BoardRun run(BoardId::kServo, engine::kMillisecond);
    LearnerStandIn learner(run, 60 * kInstructionsPerMs);
    const BootResult result = run.run("servo", {}, &learner);
    const std::string report = "*** unhandled exception: vector 96 (user vector)";
    ASSERT_EQ(result.stop, BootStop::kReturnedToMonitor) << result.console;
    EXPECT_NE(result.console.find(report), std::string::npos) << result.console;
    EXPECT_FALSE(learner.amplifiers_on());
    EXPECT_EQ(largest_dac_volts(run.cage()), 0.0);
    ASSERT_TRUE(learner.console_when_off().has_value()) << "the amplifiers never came on";
    EXPECT_EQ(learner.console_when_off()->find(report), std::string::npos);
}

struct IsrPhase {
    unsigned ticks = 0;
    unsigned changed = 0;
    bool fpcr_clean = false;
};

std::optional<IsrPhase> isr_phase(const std::string& console, const std::string& name) {
    const auto at = console.find(name + ": ");
    if (at == std::string::npos) {
        return std::nullopt;
    }
    IsrPhase phase;
    char fpcr[8] = {};
    if (std::sscanf(console.c_str() + at + name.size() + 2,
                    "%u ticks, %u of 9 68881 registers changed, FPCR in the ISR %3s", &phase.ticks,
                    &phase.changed, fpcr) != 3) {
        return std::nullopt;
    }
    phase.fpcr_clean = std::string(fpcr) == "0";
    return phase;
}

TEST(IsrCheckImage, TheFpuEntryKeepsThe68881ForTheInterruptedCodeAndTheIntegerOneDoesNot) {
    BoardRun run(BoardId::kServo);  // PI/T 0's timer interrupts the servo board
    const BootResult result = run.run("isr_check", {});
    const std::optional<IsrPhase> saved = isr_phase(result.console, "saved");
    const std::optional<IsrPhase> untouched = isr_phase(result.console, "untouched");
    ASSERT_TRUE(saved && untouched) << result.console;
    EXPECT_GT(saved->ticks, 10u);
    EXPECT_EQ(saved->changed, 0u) << result.console;
    EXPECT_TRUE(saved->fpcr_clean);
    EXPECT_EQ(result.fsaves, saved->ticks);  // only the FPU entry saves
    EXPECT_EQ(result.frestores, saved->ticks);
    // The control: the same body through the integer entry clobbers the background's
    // FP0/FP1 and runs in its rounding mode.
    EXPECT_GT(untouched->ticks, 10u);
    EXPECT_GT(untouched->changed, 0u) << result.console;
    EXPECT_FALSE(untouched->fpcr_clean);
}

TEST(IsrCheckImage, ABreakpointReachesTheMonitorsHandlerThroughTheSafeState) {
    BoardRun run(BoardId::kServo);
    const BootResult result = run.run("isr_check", {});
    EXPECT_EQ(result.stop, BootStop::kMonitorCaughtVector) << result.console;
    EXPECT_EQ(result.vector, 46u);  // TRAP #14, the monitor's breakpoint
    const auto breakpoint = result.console.find("breakpoint");
    ASSERT_NE(breakpoint, std::string::npos) << result.console;
    EXPECT_NE(result.console.find("safe state reached", breakpoint), std::string::npos)
        << result.console;
    EXPECT_EQ(result.console.find("back from the monitor"), std::string::npos);
}

TEST(BootCheckImage, StaticConstructorsNewlibMathsAndFloatPrintfRunOnThe68881) {
    const BootResult result = boot("boot_check");
    EXPECT_NE(result.console.find("static constructor ran: 42"), std::string::npos)
        << result.console;
    EXPECT_NE(result.console.find("boot_check on Ironics IV-3201A, 68881 present"),
              std::string::npos)
        << result.console;
    EXPECT_NE(result.console.find("sqrt(2) = 1.414214"), std::string::npos) << result.console;
    EXPECT_NE(result.console.find("size_t 4"), std::string::npos) << result.console;
}

TEST(BootCheckImage, IllegalInstructionReachesTheDefaultHandlerWithItsVectorAndPc) {
    const BootResult result = boot("boot_check");
    const std::string marker = "illegal instruction at 0x";
    const auto at = result.console.find(marker);
    ASSERT_NE(at, std::string::npos) << result.console;
    const std::string address = result.console.substr(at + marker.size(), 8);

    EXPECT_NE(result.console.find("*** unhandled exception: vector 4 (illegal instruction) PC 0x" +
                                  address),
              std::string::npos)
        << result.console;
    EXPECT_EQ(result.console.find("not reached"), std::string::npos) << result.console;
    EXPECT_EQ(result.exceptions_taken, 1u);
    EXPECT_EQ(result.stop, BootStop::kReturnedToMonitor) << result.console;
}

}  // namespace
}  // namespace mitpar

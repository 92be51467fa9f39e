// The three cross-built images together on the emulated cage: each boots and prints its
// banner, they find each other's DPRAM blocks, the heartbeats flow (the learner counts the
// servo's; the servo turns the amplifiers on once it hears the learner's) and the
// consoles answer. The images are the m68k build's (./mitpar firmware).
#include "host_sim/emulated/emulated_cage.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "board/cage/cage_table.hpp"
#include "board/ironics_iv3201a/board_table.hpp"
#include "host_sim/plant/presets.hpp"
#include "tests/host_sim/emulated/product_images.hpp"

namespace mitpar::emulated {
namespace {

using engine::kMillisecond;
using hal::BoardId;
using testing::amplifiers_on;
using testing::image_path;
using testing::images_built;
using testing::kBoards;
using testing::learner_heartbeats;

constexpr unsigned kTickVector = board::cage::kServoTickConfig.vector;

void boot_all(EmulatedCage& cell) {
    for (const BoardId board : kBoards) {
        cell.boot(board, image_path(board).string());
    }
}

constexpr engine::SimTime kServoStatusAt = 100 * kMillisecond;
constexpr engine::SimTime kAmplifiersBy = 400 * kMillisecond;
constexpr engine::SimTime kAnswerTime = 80 * kMillisecond;

TEST(EmulatedCage, TheThreeImagesBootTogetherTalkThroughTheDpramAndTheServoEnablesTheAmplifiers) {
    ASSERT_TRUE(images_built());
    EmulatedCage cell(plant::preset("coke_can"), 1);
    boot_all(cell);
    const auto wall_start = std::chrono::steady_clock::now();
    // The servo answers at its console while the amplifiers are still off.
    cell.run_for(kServoStatusAt);
    cell.type(BoardId::kServo, "status");
    // It turns the amplifiers on when it first hears the learner's heartbeat in its DPRAM
    // block, once both have booted.
    while (!amplifiers_on(cell.cage()) && cell.now() < kAmplifiersBy) {
        cell.run_for(kMillisecond);
    }
    const engine::SimTime amplifiers_at = cell.now();
    ASSERT_TRUE(amplifiers_on(cell.cage())) << cell.console(BoardId::kServo);
    cell.type(BoardId::kLearner, "status");
    cell.run_for(kAnswerTime);
    const double wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

    for (const BoardId board : kBoards) {
        const EmulatedCpu& cpu = cell.cpu(board);
        const std::string& console = cell.console(board);
        SCOPED_TRACE(std::string(hal::to_string(board)) + " console:\n" + console);
        EXPECT_EQ(cpu.state(), CpuState::kRunning) << cpu.fault();
        EXPECT_NE(console.find(std::string("MITPAR ") + hal::to_string(board) + " image "),
                  std::string::npos);
        EXPECT_EQ(cell.cage().bus(board).bus_error_count(), 0u);
    }
    const std::string& servo = cell.console(BoardId::kServo);
    const std::string& learner = cell.console(BoardId::kLearner);
    EXPECT_TRUE(amplifiers_on(cell.cage())) << servo;
    EXPECT_NE(servo.find("servo disabled, amplifiers off, tick "), std::string::npos) << servo;
    EXPECT_NE(learner.find("state: idle"), std::string::npos) << learner;
    EXPECT_GT(learner_heartbeats(learner), 0) << learner;  // the servo's, through the DPRAM
    EXPECT_NE(servo.find("heartbeat age "), std::string::npos) << servo;
    // The servo's tick keeps off the 68881 (firmware/servo/servo_controller.hpp): its entry
    // is the integer one, no FSAVE or FRESTORE (stood in for through the
    // illegal-instruction vector) on any of its interrupts.
    const toolchain::ExceptionCounts& servo_cpu = cell.cpu(BoardId::kServo).stats().exceptions;
    EXPECT_GT(servo_cpu.interrupts_taken, 100u);
    EXPECT_EQ(servo_cpu.fsaves, 0u);
    EXPECT_EQ(servo_cpu.frestores, 0u);
    // What the board costs: the servo tick's handler timed entry to RTE, its stack used
    // and painted no further than the stack's size, and no handler left open twice over.
    const EmulatedCpu& servo_board = cell.cpu(BoardId::kServo);
    const InterruptTiming::Handler& tick = servo_board.interrupt_timing().handler(kTickVector);
    EXPECT_GT(tick.runs, 100u);
    EXPECT_GT(tick.max_cycles, tick.cycles / tick.runs / 2);
    EXPECT_GE(servo_board.interrupt_timing().max_depth(), 1u);
    EXPECT_EQ(servo_board.interrupt_timing().overflows(), 0u);
    for (const BoardId board : kBoards) {
        EXPECT_GT(cell.cpu(board).stack_high_water(), 0u) << hal::to_string(board);
        EXPECT_LT(cell.cpu(board).stack_high_water(), board::iv3201a::kStackSize)
            << hal::to_string(board);
    }

    std::printf(
        "emulated cage: %.0f ms simulated in %.2f s wall (%.1f sim ms per wall s); "
        "amplifiers on at %.1f ms\n",
        static_cast<double>(cell.now()) / kMillisecond, wall_seconds,
        static_cast<double>(cell.now()) / kMillisecond / wall_seconds,
        static_cast<double>(amplifiers_at) / kMillisecond);
    for (const BoardId board : kBoards) {
        const CpuStats& stats = cell.cpu(board).stats();
        std::printf(
            "  %-8s %10llu instructions %11llu cycles %8llu blocks %7llu device accesses "
            "%7llu VME memory accesses %6u interrupts %6u FSAVEs %6llu untimed\n",
            hal::to_string(board), static_cast<unsigned long long>(stats.instructions),
            static_cast<unsigned long long>(stats.cycles),
            static_cast<unsigned long long>(stats.blocks),
            static_cast<unsigned long long>(stats.device_accesses),
            static_cast<unsigned long long>(stats.vme_memory_accesses),
            stats.exceptions.interrupts_taken, stats.exceptions.fsaves,
            static_cast<unsigned long long>(stats.unknown_instructions));
        const EmulatedCpu& cpu = cell.cpu(board);
        std::printf(
            "  %-8s stack %u of %u bytes, handlers nested %u deep, worst latency %llu "
            "clocks\n",
            hal::to_string(board), cpu.stack_high_water(), board::iv3201a::kStackSize,
            cpu.interrupt_timing().max_depth(),
            static_cast<unsigned long long>(cpu.interrupt_timing().max_latency_cycles()));
        for (unsigned vector = 0; vector < InterruptTiming::kVectors; ++vector) {
            const InterruptTiming::Handler& h = cpu.interrupt_timing().handler(vector);
            if (h.runs != 0) {
                std::printf(
                    "    vector 0x%02X: %llu runs, clocks mean %llu max %llu, "
                    "instructions mean %llu max %llu\n",
                    vector, static_cast<unsigned long long>(h.runs),
                    static_cast<unsigned long long>(h.cycles / h.runs),
                    static_cast<unsigned long long>(h.max_cycles),
                    static_cast<unsigned long long>(h.instructions / h.runs),
                    static_cast<unsigned long long>(h.max_instructions));
            }
        }
    }
}

// What each CPU did, instruction for instruction: the same images and inputs give the
// same run.
std::string run_digest(EmulatedCage& cell) {
    std::string digest;
    for (const BoardId board : kBoards) {
        const CpuStats& stats = cell.cpu(board).stats();
        digest += std::to_string(stats.instructions) + "/" + std::to_string(stats.cycles) + "/" +
                  std::to_string(stats.exceptions.interrupts_taken) + "\n" + cell.console(board);
    }
    return digest;
}

TEST(EmulatedCage, TheSameImagesAndInputsGiveTheSameRun) {
    ASSERT_TRUE(images_built());
    std::string digests[2];
    for (std::string& digest : digests) {
        EmulatedCage cell(plant::preset("coke_can"), 1);
        boot_all(cell);
        cell.run_for(100 * kMillisecond);
        cell.type(BoardId::kLearner, "status");
        cell.run_for(20 * kMillisecond);
        digest = run_digest(cell);
    }
    EXPECT_EQ(digests[0], digests[1]);
    EXPECT_NE(digests[0].find("MITPAR learner image "), std::string::npos) << digests[0];
}

TEST(EmulatedCage, ABoardBootedLaterRunsFromItsBootOnInLockstep) {
    ASSERT_TRUE(images_built());
    EmulatedCage cell(plant::preset("coke_can"), 1);
    cell.boot(BoardId::kServo, image_path(BoardId::kServo).string());
    cell.run_for(20 * kMillisecond);
    cell.boot(BoardId::kLearner, image_path(BoardId::kLearner).string());
    cell.run_for(30 * kMillisecond);
    constexpr std::uint64_t kClocksPerMs = EmulatedCage::kCpuClockHz / 1000;
    const std::uint64_t servo = cell.cpu(BoardId::kServo).stats().cycles;
    const std::uint64_t learner = cell.cpu(BoardId::kLearner).stats().cycles;
    // Each past its own share of the time by at most a block (well under kSlack clocks);
    // the board never booted ran nothing.
    constexpr std::uint64_t kSlack = 2000;
    EXPECT_GE(servo, 50 * kClocksPerMs);
    EXPECT_LT(servo, 50 * kClocksPerMs + kSlack);
    EXPECT_GE(learner, 30 * kClocksPerMs);
    EXPECT_LT(learner, 30 * kClocksPerMs + kSlack);
    EXPECT_EQ(cell.cpu(BoardId::kForceIo).stats().cycles, 0u);
    EXPECT_EQ(cell.cpu(BoardId::kForceIo).state(), CpuState::kIdle);
}

// The profile accounts for every block the servo ran and every clock charged at a block's
// start (a fall-through credit only takes clocks back); it prints where the clocks went,
// block by block, for a symbol lookup (m68k-elf-addr2line -f -C -e servo.elf ADDRESS).
TEST(EmulatedCage, TheProfileAccountsForEveryBlockAndClockTheServoRan) {
    ASSERT_TRUE(images_built());
    EmulatedCage cell(plant::preset("coke_can"), 1);
    cell.cpu(BoardId::kServo).set_profiling(true);
    boot_all(cell);
    cell.run_for(400 * kMillisecond);
    const EmulatedCpu& servo = cell.cpu(BoardId::kServo);
    std::uint64_t runs = 0;
    std::uint64_t cycles = 0;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> by_cycles;
    for (const auto& [address, block] : servo.profile()) {
        runs += block.runs;
        cycles += block.cycles;
        by_cycles.emplace_back(block.cycles, address);
    }
    const CpuStats& stats = cell.cpu(BoardId::kServo).stats();
    EXPECT_EQ(runs, stats.blocks);
    // On top of the blocks' clocks come only the accesses' wait states (a fall-through
    // credit takes clocks back) and the time in STOP.
    EXPECT_GE(cycles, stats.cycles - stats.wait_cycles - stats.idle_cycles);
    EXPECT_TRUE(cell.cpu(BoardId::kLearner).profile().empty());
    std::sort(by_cycles.rbegin(), by_cycles.rend());
    std::printf("servo: the blocks with the most clocks over 400 ms (%llu clocks in all)\n",
                static_cast<unsigned long long>(cycles));
    for (std::size_t i = 0; i < by_cycles.size() && i < 15; ++i) {
        const auto& [block_cycles, address] = by_cycles[i];
        std::printf("  0x%06X %5.1f%% %10llu clocks %8llu runs\n", address,
                    100.0 * static_cast<double>(block_cycles) / static_cast<double>(cycles),
                    static_cast<unsigned long long>(block_cycles),
                    static_cast<unsigned long long>(servo.profile().at(address).runs));
    }
}

// An interrupt whose vector the image never installed reaches the image's own default
// handler (board/ironics_iv3201a/exceptions.cpp), which names it on the console and goes
// back to the monitor: the learner's mailbox answering its acknowledge with a user vector
// the learner has no handler for, and with vector 24, the spurious interrupt's.
void expect_learner_reports_vector(unsigned vector, const std::string& name) {
    namespace mb = board::iv3201a::mailbox;
    EmulatedCage cell(plant::preset("coke_can"), 1);
    boot_all(cell);
    // Until the learner's prompt: its start-up, mailbox included, is done.
    const EmulatedCpu& learner = cell.cpu(BoardId::kLearner);
    const auto prompted = [&] {
        return cell.console(BoardId::kLearner).find("learner> ") != std::string::npos;
    };
    while (!prompted() && cell.now() < kAmplifiersBy) {
        cell.run_for(kMillisecond);
    }
    ASSERT_TRUE(prompted()) << cell.console(BoardId::kLearner);
    cell.cage()
        .bus(BoardId::kLearner)
        .write8(mb::kLocalBase + mb::kLane.offset_of(mb::reg::kVector),
                static_cast<std::uint8_t>(vector));
    cell.cage()
        .bus(BoardId::kServo)
        .write8(board::cage::local_a16(
                    board::cage::kMailboxA16Address[hal::index_of(BoardId::kLearner)]),
                mb::kRingValue);
    cell.run_for(20 * kMillisecond);
    const std::string& console = cell.console(BoardId::kLearner);
    EXPECT_NE(
        console.find("unhandled exception: vector " + std::to_string(vector) + " (" + name + ")"),
        std::string::npos)
        << console;
    EXPECT_EQ(learner.state(), CpuState::kReturnedToMonitor) << learner.fault();
}

TEST(EmulatedCage, AnInterruptTheImageHasNoHandlerForReachesItsDefaultHandler) {
    ASSERT_TRUE(images_built());
    constexpr unsigned kUninstalledUserVector = board::iv3201a::mailbox::kVector + 1;
    expect_learner_reports_vector(kUninstalledUserVector, "user vector");
}

TEST(EmulatedCage, ASpuriousInterruptReachesTheImagesDefaultHandler) {
    ASSERT_TRUE(images_built());
    expect_learner_reports_vector(board::iv3201a::vector::kSpurious, "spurious interrupt");
}

}  // namespace
}  // namespace mitpar::emulated

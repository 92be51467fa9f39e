// The servo tick on the board through an assembly and a trip, in the cycle model's clocks
// (simulated, never wall time): holding before the series, following the set points (the
// ticks whose pose ends a move among them), the ticks a status and heartbeat publish is
// due on (every publish_every-th), and the tick that trips when the learner's heartbeat
// stops (the learner typed `exit`). Every kind of tick must fit half its period (8,000
// clocks at 16 MHz) at the manual's worst case: what leaves the board is the background's
// (firmware/servo/servo_image.hpp). And the servo must take every tick of its 1 kHz timer:
// the ticks taken must be the milliseconds that passed. The images are the m68k build's
// (./mitpar firmware).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <regex>
#include <string>

#include "board/cage/cage_table.hpp"
#include "firmware/servo/servo_image.hpp"
#include "host_sim/emulated/emulated_cage.hpp"
#include "host_sim/plant/presets.hpp"
#include "tests/host_sim/emulated/product_images.hpp"

namespace mitpar::emulated {
namespace {

using engine::kMillisecond;
using engine::SimTime;
using hal::BoardId;
using testing::amplifiers_on;
using testing::image_path;
using testing::images_built;
using testing::kBoards;

constexpr unsigned kTickVector = board::cage::kServoTickConfig.vector;
constexpr std::uint64_t kPeriodClocks = EmulatedCage::kCpuClockHz / 1000;
constexpr std::uint64_t kBudgetClocks = kPeriodClocks / 2;

constexpr SimTime kAmplifiersBy = 400 * kMillisecond;
constexpr SimTime kHoldTime = 50 * kMillisecond;
constexpr SimTime kSeriesTime = 2500 * kMillisecond;  // a few dozen NAP steps
constexpr SimTime kStopTime = 100 * kMillisecond;
constexpr SimTime kTripBy = 200 * kMillisecond;  // the heartbeat timeout is 50 ms
// The servo's `status` is about a kilobyte at 9600 baud, written by its background.
constexpr SimTime kAnswerBy = 2000 * kMillisecond;

// A publish is due on the image's publish_every-th tick and every publish_every-th after.
const std::uint32_t kPublishEvery = firmware::servo::ServoImageConfig{}.publish_every;

// The tick handler's clocks, phase by phase, at the cache case and the worst case: a
// tick's clocks are added to the handler's totals at its RTE, so running the cage a quantum
// (800 clocks) at a time sees each tick end on its own.
class TickLog {
  public:
    struct Clocks {
        std::uint64_t ticks = 0;
        std::uint64_t total = 0;
        std::uint64_t max = 0;
        std::uint64_t mean() const { return ticks == 0 ? 0 : total / ticks; }
        void add(std::uint64_t ended, std::uint64_t clocks) {
            ticks += ended;
            total += clocks;
            max = std::max(max, clocks / ended);
        }
    };
    struct Phase {
        Clocks cache;
        Clocks worst;
    };

    explicit TickLog(const EmulatedCpu& servo) : servo_(servo) {}

    // Ticks on which a publish was due go to `publishing` as well.
    void run(EmulatedCage& cell, SimTime duration, Phase& phase) {
        const SimTime end = cell.now() + duration;
        while (cell.now() < end) {
            cell.run_for(EmulatedCage::kQuantum);
            const InterruptTiming::Handler& h = servo_.interrupt_timing().handler(kTickVector);
            if (h.runs != runs_) {
                const std::uint64_t ended = h.runs - runs_;
                const std::uint64_t cache = h.cycles - cycles_;
                const std::uint64_t worst = h.worst_case_cycles - worst_cycles_;
                phase.cache.add(ended, cache);
                phase.worst.add(ended, worst);
                if (ended == 1 && h.runs % kPublishEvery == 0) {
                    publishing.cache.add(ended, cache);
                    publishing.worst.add(ended, worst);
                }
                runs_ = h.runs;
                cycles_ = h.cycles;
                worst_cycles_ = h.worst_case_cycles;
            }
        }
    }

    Phase publishing;

  private:
    const EmulatedCpu& servo_;
    std::uint64_t runs_ = 0;
    std::uint64_t cycles_ = 0;
    std::uint64_t worst_cycles_ = 0;
};

// Types `status` at the servo and runs the cage until its answer shows `pattern` (at most
// kAnswerBy): the number the pattern's first group matched, or -1.
long answer(EmulatedCage& cell, TickLog& log, const char* pattern, TickLog::Phase& phase) {
    const std::size_t from = cell.console(BoardId::kServo).size();
    cell.type(BoardId::kServo, "status");
    const std::regex number(pattern);
    std::smatch match;
    for (SimTime t = 0; t < kAnswerBy; t += 10 * kMillisecond) {
        log.run(cell, 10 * kMillisecond, phase);
        const std::string reply = cell.console(BoardId::kServo).substr(from);
        if (std::regex_search(reply, match, number)) {
            return std::stol(match[1].str());
        }
    }
    return -1;
}

void print(const char* what, const TickLog::Phase& p) {
    std::printf(
        "  %-34s %5llu ticks, clocks mean / max: cache %5llu / %5llu, worst %5llu / %5llu\n", what,
        static_cast<unsigned long long>(p.cache.ticks),
        static_cast<unsigned long long>(p.cache.mean()),
        static_cast<unsigned long long>(p.cache.max),
        static_cast<unsigned long long>(p.worst.mean()),
        static_cast<unsigned long long>(p.worst.max));
}

TEST(ServoTickBudget, TheServoTakesEveryTickThroughAnAssemblyAndATrip) {
    ASSERT_TRUE(images_built());
    EmulatedCage cell(plant::preset("coke_can"), 1);
    for (const BoardId board : kBoards) {
        cell.boot(board, image_path(board).string());
    }
    const EmulatedCpu& servo = cell.cpu(BoardId::kServo);
    TickLog log(servo);
    TickLog::Phase booting;
    TickLog::Phase holding;
    TickLog::Phase series;
    TickLog::Phase tripping;
    while (!amplifiers_on(cell.cage()) && cell.now() < kAmplifiersBy) {
        log.run(cell, kMillisecond, booting);
    }
    ASSERT_TRUE(amplifiers_on(cell.cage())) << cell.console(BoardId::kServo);
    const SimTime amplifiers_at = cell.now();
    const std::uint64_t ticks_at = servo.interrupt_timing().handler(kTickVector).runs;
    log.run(cell, kHoldTime, holding);

    cell.type(BoardId::kLearner, "start 1");
    log.run(cell, kSeriesTime, series);
    // Answered by the background while the servo follows the series.
    const long moves = answer(cell, log, "moves: ([0-9]+) done", series);

    // Without the learner's heartbeat the servo trips, reports it and stays off.
    cell.type(BoardId::kLearner, "stop");
    log.run(cell, kStopTime, series);
    cell.type(BoardId::kLearner, "exit");
    for (SimTime t = 0; t < kTripBy && amplifiers_on(cell.cage()); t += kMillisecond) {
        log.run(cell, kMillisecond, tripping);
    }
    log.run(cell, 20 * kMillisecond, tripping);
    const long trip_tick = answer(cell, log, "learner heartbeat lost at tick ([0-9]+)", tripping);

    const InterruptTiming::Handler& tick = servo.interrupt_timing().handler(kTickVector);
    const std::uint64_t elapsed_ms = (cell.now() - amplifiers_at) / kMillisecond;
    const std::uint64_t ticks_taken = tick.runs - ticks_at;
    std::printf("servo tick: %llu taken in %llu ms; budget %llu clocks (half the period)\n",
                static_cast<unsigned long long>(ticks_taken),
                static_cast<unsigned long long>(elapsed_ms),
                static_cast<unsigned long long>(kBudgetClocks));
    print("booting, amplifiers off", booting);
    print("holding, amplifiers on", holding);
    print("series (following, moves done)", series);
    print("a publish due (every phase)", log.publishing);
    print("learner gone (trip, then tripped)", tripping);
    std::printf("  all: %llu ticks, clocks max: cache %llu, worst %llu\n",
                static_cast<unsigned long long>(tick.runs),
                static_cast<unsigned long long>(tick.max_cycles),
                static_cast<unsigned long long>(tick.max_worst_case_cycles));

    const std::string& console = cell.console(BoardId::kServo);
    SCOPED_TRACE("servo console:\n" + console + "\nlearner console:\n" +
                 cell.console(BoardId::kLearner));
    EXPECT_EQ(servo.state(), CpuState::kRunning) << servo.fault();
    // The run did what it is measured for: moves followed and done, then a trip.
    EXPECT_GE(moves, 5);
    EXPECT_GT(trip_tick, 0);
    EXPECT_NE(console.find("servo tripped, amplifiers off"), std::string::npos);
    EXPECT_FALSE(amplifiers_on(cell.cage()));
    EXPECT_GT(tripping.worst.ticks, 20u);

    // Every kind of tick within half its period at the worst case, and so every tick
    // taken: a tick every millisecond (one may be under way at either end of the count).
    EXPECT_LE(holding.worst.max, kBudgetClocks);
    EXPECT_LE(series.worst.max, kBudgetClocks);
    EXPECT_GT(log.publishing.worst.ticks, ticks_taken / kPublishEvery / 2);
    EXPECT_LE(log.publishing.worst.max, kBudgetClocks);
    EXPECT_LE(tripping.worst.max, kBudgetClocks);
    EXPECT_LE(tick.max_worst_case_cycles, kBudgetClocks);
    EXPECT_GE(ticks_taken + 2, elapsed_ms);
}

}  // namespace
}  // namespace mitpar::emulated

// The lockstep scheduler: runs the three images' ticks, interrupts and background loops
// and the plant in simulated time, deterministically, on one thread. Time jumps from one
// event to the next; nothing waits on a wall clock.
//
// Events: the plant step (every plant_dt), the device models' own events (MC68230 timer
// zero detects, paced JR3 words strobed into the port latch; the cage predicts them),
// each image's background slot (background_passes passes every background_period),
// scheduled faults and the watchdog check. At one instant, in this fixed order:
//   1. faults due at that time, in the order they were scheduled
//   2. the plant step (physics first: a tick at the same instant reads the new encoders)
//   3. interrupts: boards servo, force/IO, learner; on each the highest level first
//      (cage_table.hpp kIrqRoutes); repeated until no request is up, since a handler may
//      raise another (a doorbell); a board's mask (InterruptControl) holds its requests
//   4. background passes: servo, force/IO, learner, each followed by step 3
//   5. the watchdog, then the caller's stop condition
// Image code runs to completion at one instant: an interrupt never preempts a pass.
//
// Watchdog: an attached image whose progress() has not changed for watchdog_timeout
// stops the run with a message naming it (a stalled participant must not hang the
// others). An interrupt request that its handler never clears stops it too.
#pragma once

#include <cstdint>
#include <string>

#include "hal/board_id.hpp"
#include "host_sim/engine/cage_model.hpp"
#include "host_sim/engine/faults.hpp"
#include "host_sim/engine/image_runner.hpp"
#include "host_sim/engine/sim_time.hpp"
#include "host_sim/engine/trace.hpp"

namespace mitpar::engine {

struct SchedulerConfig {
    SimTime plant_dt = kMillisecond;
    SimTime background_period[hal::kBoardCount] = {250 * kMicrosecond, 250 * kMicrosecond,
                                                   kMillisecond};
    unsigned background_passes = 1;  // per period
    SimTime watchdog_timeout = 100 * kMillisecond;
    SimTime watchdog_check = kMillisecond;
    unsigned max_interrupts_per_instant = 10'000;
    bool keep_trace_events = false;
};

enum class StopReason { kTimeLimit, kCondition, kStalled, kInterruptStorm, kStartFailed };

const char* to_string(StopReason reason);

struct RunResult {
    StopReason reason = StopReason::kTimeLimit;
    SimTime time = 0;
    hal::BoardId board = hal::BoardId::kServo;  // the stalled or failing one
    std::string message;                        // empty for kTimeLimit and kCondition
};

class Scheduler {
  public:
    // Throws std::invalid_argument for a zero plant step, background period or watchdog
    // check.
    Scheduler(CageModel& cage, const SchedulerConfig& config = {});

    // At most one image per board; images start (start()) when the first run begins.
    void attach(hal::BoardId board, ImageRunner& image);
    FaultInjector& faults() { return faults_; }

    using StopCondition = bool (*)(void* context);
    // Runs every event up to and including `limit` (absolute sim time), or until the
    // condition holds after an instant, or the watchdog fires.
    RunResult run_until(SimTime limit, StopCondition condition = nullptr, void* context = nullptr);
    RunResult run_for(SimTime duration) { return run_until(cage_.now() + duration); }

    SimTime now() const { return cage_.now(); }
    const Trace& trace() const { return trace_; }
    Trace& trace() { return trace_; }
    bool stalled(hal::BoardId board) const { return stalled_[hal::index_of(board)]; }
    std::uint64_t interrupts_delivered() const { return interrupts_; }

  private:
    struct Slot {
        ImageRunner* image = nullptr;
        SimTime next_background = 0;
        std::uint64_t last_progress = 0;
        SimTime last_change = 0;
    };

    bool start_images(RunResult& result);
    SimTime next_event() const;
    void update_next_own();
    void run_instant(SimTime t);
    void run_own_instant(SimTime t);  // the plant, background passes or watchdog are due
    bool deliver_interrupts();
    void update_stalled_routes();  // after stalled_ changes
    void check_watchdog(SimTime t);

    CageModel& cage_;
    SchedulerConfig config_;
    FaultInjector faults_;
    Trace trace_;
    Slot slots_[hal::kBoardCount];
    bool stalled_[hal::kBoardCount] = {};
    std::uint32_t stalled_routes_ = 0;  // bit r: route r's board is stalled (held, not lost)
    bool started_ = false;
    SimTime next_plant_ = 0;
    SimTime next_watchdog_ = 0;
    SimTime next_own_ = 0;  // the soonest of the above and the background slots
    std::uint64_t interrupts_ = 0;
    bool stop_ = false;
    RunResult stop_result_;
};

}  // namespace mitpar::engine

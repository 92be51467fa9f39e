// The learner image's series machine: runs learner::MoveDriver against the set-point and
// force channels, one step per Settled message, and learns after every inserted peg.
//
//   idle --start(N)--> per assembly:
//     AssemblyRecord{kStarted}  (the host simulation presents a new peg and hole now)
//     request_offset_reset      -> on_offsets_reset(result)
//     SetPoint(start pose)      -> on_settled(move id) -> MoveDriver::step -> SetPoint ...
//     end: inserted  -> backtrack into the table, start its save (TableStore)
//          every end -> withdraw (SetPoint straight up to retract_z); the next
//          assembly begins (or the series ends: idle) when the withdraw settled, since
//          the offset reset needs the peg out of the hole; at once if the withdraw
//          could not be sent; a fault Abort or stop() ends the series at once
//     AssemblyRecord{result}, then one BranchPointRecord per branch point, in order
//   then the next assembly, until N are done, stop() or a fault Abort (sensor, servo,
//   heartbeat: the cell needs the operator; an overload only ends its assembly).
//
// The branch-point records and then the save go out in pieces, one per work() call (a
// background pass; none in the pass that ended the assembly), so that no pass holds the
// learner (and its heartbeat) for long. An Abort in kFinishing is taken as one between
// assemblies. Until
// both are out the next assembly does not begin: a withdraw that settles first, or a
// start() or probe() after an end that left the learner idle, waits in kFinishing, and
// work() begins it once they are out. Nothing of the next assembly can therefore mix with
// the last one's records or change the table under its save. stop() in kFinishing ends the
// run there; the save and records still finish.
//
// The §4.1 probe (probe(N)) runs through the same machine: each approach is announced
// (ProbeRecord{kStarted}: the host presents the tilted hole), starts like an assembly
// (offset reset, start pose), then ProbeDriver steps down the NAP, one ProbeRecord{kStep}
// per increment under the force limit, until its result record (reached the limit, gave up
// after probe_travel, or aborted: the same aborts, timeouts and overload wait end it as
// they end an assembly); then the withdraw, and the next approach. It learns nothing.
// A series and a probe exclude each other: running() covers both.
//
// A Settled (or offset answer) for anything but the move in flight is counted and ignored.
// The grip pose of a measurement is the servo's report for that move (ServoStatus with
// its id: axes X, Z, Tilt) when one came, else the commanded grip. The forces are the
// Settled mean in the task frame (Fx, Fz, Fθ = My), as force_io publishes them; the driver
// forms its own ΔF/ΔZ from consecutive measurements, so Settled::d_dz is not used.
// Time only enters through tick(now); durations use the latest tick.
#pragma once

#include <cstddef>
#include <cstdint>

#include "firmware/common/send_failures.hpp"
#include "firmware/learner/learner_outputs.hpp"
#include "firmware/learner/names.hpp"
#include "firmware/learner/probe_driver.hpp"
#include "firmware/learner/series_window.hpp"
#include "firmware/learner/service_settings.hpp"
#include "firmware/learner/table_store.hpp"
#include "firmware/protocol/messages.hpp"
#include "hal/status.hpp"
#include "hal/time.hpp"
#include "learner/config.hpp"
#include "learner/move_driver.hpp"
#include "learner/state_table.hpp"

namespace mitpar::firmware::learner {

std::uint64_t seed_for(std::uint64_t seed, std::uint32_t assembly);

struct LearnerStatus {
    SeriesState state = SeriesState::kIdle;
    RunKind kind = RunKind::kSeries;  // of the running (or last) run; the counts below are its
    std::uint32_t series_length = 0;
    std::uint32_t assembly = 0;  // current (running) or last (idle), 1-based; 0: none yet
    std::uint32_t completed = 0;
    std::uint32_t inserted = 0;
    mitpar::learner::SearchBranch branch = mitpar::learner::SearchBranch::kNone;
    std::uint32_t move_id = 0;
    std::size_t table_size = 0;
    std::size_t table_capacity = 0;
    std::uint32_t table_generation = 0;  // of the stored copy; 0: never stored
    bool have_last = false;
    protocol::AssemblyOutcome last_outcome = protocol::AssemblyOutcome::kInserted;
    protocol::AssemblyReason last_reason = protocol::AssemblyReason::kNone;
    bool have_window = false;
    mitpar::learner::PerformanceWindow window{};
    std::size_t window_assemblies = 0;
    std::size_t probe_results = 0;  // results of the running (or last) probe kept
    std::uint32_t stale_messages = 0;
    std::uint32_t ignored_aborts = 0;
    std::uint32_t send_failures = 0;
    std::uint32_t save_failures = 0;
    std::uint32_t states_rejected = 0;  // new states that did not fit the table
    std::uint32_t heartbeats = 0;
    // Why the last series stopped between assemblies (a refused or unanswered withdraw),
    // kNone if it did not.
    protocol::AssemblyReason stopped_between = protocol::AssemblyReason::kNone;
};

// A withdraw that overloads the sensor this many times in a row (the peg wedged in the
// hole) is left there, amplifiers off: it takes the operator's hands, not another reset.
// Measured: one simulated bold-move series needed more than 10 resets to free a peg, none
// more than 30.
inline constexpr std::uint32_t kMaxWithdrawOverloads = 30;

// Branch-point records one work() call sends at most. Measured on the emulated 68020: see
// docs/architecture.md ("The learner's end of an assembly").
inline constexpr std::uint32_t kBranchPointsPerWork = 8;

class LearnerService {
  public:
    // store may be null (no memory board): nothing is persisted.
    LearnerService(mitpar::learner::StateTable& table, TableStore* store, LearnerOutputs& out);

    // Boot: the stored table into the (empty) table; TableStore::load's verdict.
    hal::Status restore();

    // kInvalidArgument (and *bad set) if the configuration fails validation; it then is
    // not taken. A running series keeps its assembly's copy; the next assembly uses this.
    hal::Status configure(const mitpar::learner::LearnerConfig& config,
                          mitpar::learner::ConfigField* bad = nullptr);
    void set_settings(const ServiceSettings& settings) { settings_ = settings; }
    const mitpar::learner::LearnerConfig& config() const { return config_; }
    const ServiceSettings& settings() const { return settings_; }

    // kNotReady while a series or probe runs, kInvalidArgument for N outside
    // 1..kMaxSeriesLength.
    hal::Status start(std::uint32_t assemblies);
    // N probe approaches; kNotReady while a series or probe runs, kInvalidArgument for N
    // outside 1..kMaxProbeApproaches.
    hal::Status probe(std::uint32_t approaches);
    // Ends the running assembly or approach (aborted, operator) and the run. False when idle.
    bool stop();
    bool running() const { return state_ != SeriesState::kIdle; }
    RunKind kind() const { return kind_; }
    // The result records of the running (or last) probe, in order (status().probe_results).
    const protocol::ProbeRecord& probe_result(std::size_t index) const {
        return probe_results_[index];
    }

    void on_offsets_reset(protocol::OffsetResult result);
    void on_settled(const protocol::Settled& settled);
    void on_servo_status(const protocol::ServoStatus& status);
    void on_abort(const protocol::Abort& abort);
    // Heartbeat every settings().heartbeat_period, starting with the first tick.
    void tick(hal::Microseconds now);
    // One piece of the ended assembly's work: up to kBranchPointsPerWork records, or once
    // they are out one TableStore::save_step; once both are done, what waited in
    // kFinishing. Every background pass. False when nothing was left to do.
    bool work();
    // The ended assembly's save or records are not all out yet.
    bool finishing_work() const;

    // Replaces the table with `staged` and saves it (*saved: the store took it);
    // kNotReady while a series runs or finishing_work(), kOverflow if it does not fit: the table is
    // then unchanged.
    hal::Status replace_table(const mitpar::learner::StateTable& staged, bool* saved = nullptr);

    const mitpar::learner::StateTable& table() const { return table_; }
    LearnerStatus status() const;

  private:
    hal::Status begin_run(RunKind kind, std::uint32_t count, std::uint32_t most);
    void begin_assembly();
    std::uint32_t take_move_id();
    // The retract straight up to retract_z: its move id, or 0 if it could not be sent.
    std::uint32_t send_retract();
    void withdraw();
    void await_servo();
    void check_answer_timeout();
    void on_move_rejected(const protocol::Abort& abort);
    void stop_between_assemblies(protocol::AssemblyReason reason);
    void send_move(const mitpar::learner::GripCommand& command);
    // What an end does with the peg: takes it out of the hole (the retract straight up) or
    // leaves it where it is.
    enum class Peg : std::uint8_t { kLeaveInPlace, kWithdraw };
    // What the run does after an end: carries on (waits for the withdraw, else begins the
    // next assembly or approach, else is done) or halts there, idle (a fault; or an
    // overload, whose caller then waits for the servo's reset).
    enum class Then : std::uint8_t { kCarryOn, kHalt };
    // Ends the running assembly, or (a probe) the approach as aborted with `reason`.
    void end_assembly(protocol::AssemblyOutcome outcome, protocol::AssemblyReason reason, Peg peg,
                      Then then);
    void end_approach(protocol::ProbeOutcome outcome, protocol::AssemblyReason reason, Peg peg,
                      Then then);
    // After either end's record: the withdraw to wait for, the next one, or idle.
    void after_end(std::uint32_t retract_id, Then then);
    void probe_step(const mitpar::learner::Measurement& m);
    void report_probe(protocol::ProbeOutcome outcome, protocol::AssemblyReason reason);
    void learn();
    void report(protocol::AssemblyOutcome outcome, protocol::AssemblyReason reason);
    void send_branch_points();
    // Begins the next assembly, or ends the run (idle) if none is left; waits in kFinishing
    // while finishing_work().
    void carry_on();

    mitpar::learner::StateTable& table_;
    TableStore* store_;
    LearnerOutputs& out_;
    mitpar::learner::LearnerConfig config_{};
    ServiceSettings settings_{};
    mitpar::learner::MoveDriver driver_;

    SeriesState state_ = SeriesState::kIdle;
    RunKind kind_ = RunKind::kSeries;
    std::uint32_t series_length_ = 0;
    std::uint32_t assembly_ = 0;
    std::uint32_t completed_ = 0;
    std::uint32_t inserted_ = 0;
    mitpar::learner::SearchBranch branch_ = mitpar::learner::SearchBranch::kNone;

    std::uint32_t next_move_id_ = 0;
    std::uint32_t move_id_ = 0;  // the move in flight; 0: none
    mitpar::learner::GripCommand commanded_{};
    mitpar::learner::GripCommand before_{};  // the move before commanded_ (a refused one's)
    bool reported_fresh_ = false;            // a ServoStatus for move_id_ arrived
    mitpar::learner::GripCommand reported_{};

    hal::Microseconds now_ = 0;
    hal::Microseconds assembly_started_ = 0;
    bool ticked_ = false;
    hal::Microseconds last_heartbeat_ = 0;
    std::uint32_t heartbeat_counter_ = 0;
    bool faulted_ = false;
    std::uint32_t servo_resets_ = 0;        // the servo's trip_resets before the last trip
    std::uint32_t withdraw_overloads_ = 0;  // overloaded withdraws since the last settled one
    hal::Microseconds waiting_since_ = 0;   // when the awaited Settled was asked for
    protocol::AssemblyReason stopped_between_ = protocol::AssemblyReason::kNone;

    bool have_last_ = false;
    protocol::AssemblyOutcome last_outcome_ = protocol::AssemblyOutcome::kInserted;
    protocol::AssemblyReason last_reason_ = protocol::AssemblyReason::kNone;
    SeriesWindow window_{};

    ProbeDriver probe_{};
    protocol::ProbeRecord probe_results_[kMaxProbeApproaches] = {};
    std::size_t probe_result_count_ = 0;

    std::uint32_t stale_ = 0;
    std::uint32_t ignored_aborts_ = 0;
    SendFailures send_failures_{};
    std::uint32_t save_failures_ = 0;
    std::uint32_t states_rejected_ = 0;

    // The ended assembly's branch points still to send (driver_.record()'s, from report_next_).
    bool reporting_ = false;
    std::uint32_t report_next_ = 0;
    std::int32_t report_remaining_ = 0;  // the stored distance of the next one, if inserted
    bool report_inserted_ = false;
    bool just_ended_ = false;  // an assembly ended since the last work()
};

}  // namespace mitpar::firmware::learner

#include "firmware/learner/learner_service.hpp"

#include "learner/backtracking.hpp"

namespace mitpar::firmware::learner {

namespace lrn = mitpar::learner;

namespace {

protocol::AssemblyReason wire_reason(lrn::Reason reason) {
    switch (reason) {
        case lrn::Reason::kNone:
        case lrn::Reason::kReachedBottom:
            return protocol::AssemblyReason::kNone;
        case lrn::Reason::kSearchExhausted:
            return protocol::AssemblyReason::kNoMoveLeft;
        case lrn::Reason::kMoveLimit:
            return protocol::AssemblyReason::kMoveLimit;
        case lrn::Reason::kInvalidMeasurement:
            return protocol::AssemblyReason::kInvalidMeasurement;
        case lrn::Reason::kInvalidConfig:
            return protocol::AssemblyReason::kInvalidConfig;
        case lrn::Reason::kAborted:
            return protocol::AssemblyReason::kOperator;
    }
    return protocol::AssemblyReason::kNone;
}

protocol::AssemblyReason wire_reason(protocol::AbortReason reason) {
    switch (reason) {
        case protocol::AbortReason::kForceOverload:
            return protocol::AssemblyReason::kForceOverload;
        case protocol::AbortReason::kSensorFault:
            return protocol::AssemblyReason::kSensorFault;
        case protocol::AbortReason::kServoFault:
            return protocol::AssemblyReason::kServoFault;
        case protocol::AbortReason::kHeartbeatLost:
            return protocol::AssemblyReason::kLinkLost;
        case protocol::AbortReason::kOperator:
            return protocol::AssemblyReason::kOperator;
        case protocol::AbortReason::kMoveRejected:
            return protocol::AssemblyReason::kMoveRejected;
    }
    return protocol::AssemblyReason::kOperator;
}

}  // namespace

namespace {

protocol::SetPoint grip_set_point(std::uint32_t move_id, const lrn::GripCommand& pose) {
    protocol::SetPoint set_point;
    set_point.move_id = move_id;
    set_point.frame = protocol::SetPointFrame::kGrip;
    set_point.grip_x_in = static_cast<float>(pose.x);
    set_point.grip_z_in = static_cast<float>(pose.z);
    set_point.grip_theta_rad = static_cast<float>(pose.theta);
    return set_point;
}

}  // namespace

std::uint64_t seed_for(std::uint64_t seed, std::uint32_t assembly) {
    return seed * 0x9E3779B97F4A7C15ull + assembly;
}

LearnerService::LearnerService(lrn::StateTable& table, TableStore* store, LearnerOutputs& out)
    : table_(table), store_(store), out_(out), driver_(config_, table, 0) {}

hal::Status LearnerService::restore() {
    return store_ == nullptr ? hal::Status::kNotReady : store_->load(table_);
}

hal::Status LearnerService::configure(const lrn::LearnerConfig& config, lrn::ConfigField* bad) {
    const lrn::ConfigField field = lrn::validate(config);
    if (bad != nullptr) {
        *bad = field;
    }
    if (field != lrn::ConfigField::kNone) {
        return hal::Status::kInvalidArgument;
    }
    config_ = config;
    return hal::Status::kOk;
}

hal::Status LearnerService::start(std::uint32_t assemblies) {
    return begin_run(RunKind::kSeries, assemblies, kMaxSeriesLength);
}

hal::Status LearnerService::probe(std::uint32_t approaches) {
    return begin_run(RunKind::kProbe, approaches, kMaxProbeApproaches);
}

hal::Status LearnerService::begin_run(RunKind kind, std::uint32_t count, std::uint32_t most) {
    if (running()) {
        return hal::Status::kNotReady;
    }
    if (count == 0 || count > most) {
        return hal::Status::kInvalidArgument;
    }
    kind_ = kind;
    series_length_ = count;
    stopped_between_ = protocol::AssemblyReason::kNone;
    withdraw_overloads_ = 0;
    assembly_ = 0;
    completed_ = 0;
    inserted_ = 0;
    probe_result_count_ = 0;
    faulted_ = false;
    carry_on();
    return hal::Status::kOk;
}

bool LearnerService::stop() {
    if (!running()) {
        return false;
    }
    if (state_ == SeriesState::kWithdrawing || state_ == SeriesState::kAwaitingServo ||
        state_ == SeriesState::kFinishing) {
        // Between assemblies: nothing to report (the last one's records still go out).
        state_ = SeriesState::kIdle;
        move_id_ = 0;
        return true;
    }
    end_assembly(protocol::AssemblyOutcome::kAborted, protocol::AssemblyReason::kOperator,
                 state_ == SeriesState::kMoving ? Peg::kWithdraw : Peg::kLeaveInPlace, Then::kHalt);
    return true;
}

void LearnerService::begin_assembly() {
    ++assembly_;
    branch_ = lrn::SearchBranch::kNone;
    assembly_started_ = now_;
    move_id_ = 0;
    if (kind_ == RunKind::kProbe) {
        probe_ = ProbeDriver(config_, settings_.probe_travel);
        report_probe(protocol::ProbeOutcome::kStarted, protocol::AssemblyReason::kNone);
    } else {
        driver_ = lrn::MoveDriver(config_, table_, seed_for(settings_.seed, assembly_));
        protocol::AssemblyRecord started;
        started.number = assembly_;
        started.outcome = protocol::AssemblyOutcome::kStarted;
        send_failures_.count(out_.send_assembly_record(started));
    }
    state_ = SeriesState::kResetting;
    waiting_since_ = now_;
    if (!send_failures_.went(out_.request_offset_reset(assembly_))) {
        end_assembly(protocol::AssemblyOutcome::kAborted, protocol::AssemblyReason::kLinkLost,
                     Peg::kLeaveInPlace, Then::kHalt);
    }
}

std::uint32_t LearnerService::take_move_id() {
    waiting_since_ = now_;  // every move id is a Settled to wait for
    // 0 marks "no move in flight"; skip it when the counter wraps.
    if (++next_move_id_ == 0) {
        ++next_move_id_;
    }
    return next_move_id_;
}

void LearnerService::send_move(const lrn::GripCommand& command) {
    move_id_ = take_move_id();
    before_ = commanded_;
    commanded_ = command;
    reported_fresh_ = false;
    if (!send_failures_.went(out_.send_set_point(grip_set_point(move_id_, command)))) {
        // The servo will never settle a move it did not get: stop rather than wait.
        end_assembly(protocol::AssemblyOutcome::kAborted, protocol::AssemblyReason::kLinkLost,
                     Peg::kLeaveInPlace, Then::kHalt);
    }
}

void LearnerService::on_offsets_reset(protocol::OffsetResult result) {
    if (state_ != SeriesState::kResetting) {
        ++stale_;
        return;
    }
    if (result != protocol::OffsetResult::kOk) {
        end_assembly(protocol::AssemblyOutcome::kFailed,
                     protocol::AssemblyReason::kOffsetResetFailed, Peg::kLeaveInPlace,
                     Then::kCarryOn);
        return;
    }
    state_ = SeriesState::kMoving;
    send_move({settings_.start_x, settings_.start_z, settings_.start_theta});
}

void LearnerService::on_servo_status(const protocol::ServoStatus& status) {
    const bool up = status.amplifiers_enabled != 0 && status.faults == 0;
    if (state_ == SeriesState::kAwaitingServo) {
        // A status from before the trip may still be in flight: wait for one that counts a
        // reset after it (the trip may never be seen: the topic keeps only the newest).
        if (up && status.trip_resets != servo_resets_) {
            withdraw();  // reset and running again: take the peg out
        }
        return;
    }
    servo_resets_ = status.trip_resets;
    if (move_id_ == 0 || status.move_id != move_id_) {
        return;
    }
    reported_ = {status.position[hal::index_of(hal::Axis::kX)],
                 status.position[hal::index_of(hal::Axis::kZ)],
                 status.position[hal::index_of(hal::Axis::kTilt)]};
    reported_fresh_ = true;
}

void LearnerService::on_settled(const protocol::Settled& settled) {
    if (state_ == SeriesState::kWithdrawing && settled.move_id == move_id_) {
        move_id_ = 0;
        withdraw_overloads_ = 0;
        carry_on();  // the series ends (if it does) with the peg withdrawn
        return;
    }
    if (state_ != SeriesState::kMoving || settled.move_id != move_id_) {
        ++stale_;
        return;
    }
    const lrn::GripCommand& grip = reported_fresh_ ? reported_ : commanded_;
    lrn::Measurement m;
    m.fx = settled.mean.fx;
    m.fz = settled.mean.fz;
    m.ftheta = settled.mean.my;
    m.x = grip.x;
    m.z = grip.z;
    m.theta = grip.theta;
    if (kind_ == RunKind::kProbe) {
        probe_step(m);
        return;
    }
    const lrn::StepResult step = driver_.step(m);
    branch_ = step.branch;
    switch (step.outcome) {
        case lrn::Outcome::kInProgress:
            send_move(step.command);
            return;
        case lrn::Outcome::kSuccess:
            // Withdrawn like any other end: the next offset reset needs the peg out.
            end_assembly(protocol::AssemblyOutcome::kInserted, protocol::AssemblyReason::kNone,
                         Peg::kWithdraw, Then::kCarryOn);
            return;
        case lrn::Outcome::kFailure:
            end_assembly(protocol::AssemblyOutcome::kFailed, wire_reason(step.reason),
                         Peg::kWithdraw, Then::kCarryOn);
            return;
    }
}

void LearnerService::on_abort(const protocol::Abort& abort) {
    if (!running()) {
        ++ignored_aborts_;
        return;
    }
    if (abort.reason == protocol::AbortReason::kMoveRejected) {
        on_move_rejected(abort);
        return;
    }
    // Only an overload leaves the cell fit for the next assembly. It trips the servo
    // (amplifiers off, latched) with the peg perhaps still in the hole: the withdraw waits
    // until the operator's `reset` has the servo running again (on_servo_status).
    const bool overload = abort.reason == protocol::AbortReason::kForceOverload;
    faulted_ = faulted_ || !overload;
    if (state_ == SeriesState::kAwaitingServo || state_ == SeriesState::kWithdrawing ||
        state_ == SeriesState::kFinishing) {
        // No assembly to end; a fault ends the series (saying why), an overload retries the
        // withdraw once the servo is reset, up to kMaxWithdrawOverloads withdraws.
        const bool withdraw_overloaded = overload && state_ == SeriesState::kWithdrawing;
        withdraw_overloads_ += withdraw_overloaded ? 1 : 0;
        if (overload && withdraw_overloads_ < kMaxWithdrawOverloads) {
            move_id_ = 0;
            await_servo();
        } else {
            stop_between_assemblies(wire_reason(abort.reason));
        }
        return;
    }
    if (overload) {
        end_assembly(protocol::AssemblyOutcome::kAborted, wire_reason(abort.reason),
                     Peg::kLeaveInPlace, Then::kHalt);
        await_servo();
        return;
    }
    end_assembly(protocol::AssemblyOutcome::kAborted, wire_reason(abort.reason),
                 state_ == SeriesState::kMoving ? Peg::kWithdraw : Peg::kLeaveInPlace, Then::kHalt);
}

void LearnerService::tick(hal::Microseconds now) {
    now_ = now;
    check_answer_timeout();
    if (ticked_ && now - last_heartbeat_ < settings_.heartbeat_period) {
        return;
    }
    ticked_ = true;
    last_heartbeat_ = now;
    protocol::Heartbeat heartbeat;
    heartbeat.board = hal::BoardId::kLearner;
    heartbeat.counter = ++heartbeat_counter_;
    heartbeat.flags = (running() ? protocol::kHeartbeatRunning : 0u) |
                      (faulted_ ? protocol::kHeartbeatFaulted : 0u);
    send_failures_.count(out_.send_heartbeat(heartbeat));
}

bool LearnerService::finishing_work() const {
    return reporting_ || (store_ != nullptr && store_->saving());
}

bool LearnerService::work() {
    if (!finishing_work()) {
        just_ended_ = false;
        return false;
    }
    if (just_ended_) {
        // The pass that ended the assembly (backtracking, its result record, the withdraw)
        // has had its share.
        just_ended_ = false;
        return true;
    }
    // One piece a pass: the records first (the host waits for them), then the save.
    if (reporting_) {
        send_branch_points();
    } else if (!store_->save_step() && store_->last_save() != hal::Status::kOk) {
        ++save_failures_;
    }
    if (!finishing_work() && state_ == SeriesState::kFinishing) {
        carry_on();
    }
    return true;
}

void LearnerService::carry_on() {
    if (finishing_work()) {
        state_ = SeriesState::kFinishing;
    } else if (completed_ < series_length_) {
        begin_assembly();
    } else {
        state_ = SeriesState::kIdle;
    }
}

void LearnerService::learn() {
    const lrn::BacktrackResult result = lrn::backtrack(driver_.record(), table_);
    states_rejected_ += result.rejected;
    // The table stays as it is until the save is done: no assembly begins before.
    if (store_ != nullptr && store_->begin_save(table_) != hal::Status::kOk) {
        ++save_failures_;
    }
}

void LearnerService::report(protocol::AssemblyOutcome outcome, protocol::AssemblyReason reason) {
    const lrn::AssemblyRecord& record = driver_.record();
    const lrn::AssemblyMetrics& metrics = record.metrics;
    protocol::AssemblyRecord out;
    out.number = assembly_;
    out.outcome = outcome;
    out.reason = reason;
    out.necessary_x_moves = metrics.necessary_x_moves;
    out.total_x_moves = metrics.total_x_moves;
    out.new_states = metrics.new_states;
    out.states_visited = metrics.states_visited;
    out.branch_points = metrics.branch_points;
    out.sim_duration_us = now_ - assembly_started_;
    send_failures_.count(out_.send_assembly_record(out));

    // The distance backtracking stored for each point (learner/backtracking.cpp).
    report_remaining_ = record.total_net_x;
    report_inserted_ = outcome == protocol::AssemblyOutcome::kInserted;
    report_next_ = 0;
    reporting_ = record.count > 0;
    just_ended_ = true;
}

void LearnerService::send_branch_points() {
    const lrn::AssemblyRecord& record = driver_.record();
    const std::uint32_t end = record.count - report_next_ > kBranchPointsPerWork
                                  ? report_next_ + kBranchPointsPerWork
                                  : record.count;
    for (std::uint32_t i = report_next_; i < end; ++i) {
        const lrn::BranchPoint& p = record.points[i];
        protocol::BranchPointRecord point;
        point.assembly = assembly_;
        point.index = i;
        point.key_count = p.key.count;
        for (std::size_t k = 0; k < protocol::kBranchKeySlots; ++k) {
            point.key[k] = p.key.index[k];
        }
        point.net_x = p.net_x;
        point.net_theta = p.net_theta;
        point.distance = report_inserted_ ? report_remaining_ : 0;
        point.first_x_direction = p.first_x_direction;
        point.theta_direction_first_x = p.theta_direction_first_x;
        point.theta_direction_second_x = p.theta_direction_second_x;
        point.flags =
            (p.known ? protocol::kBranchKnown : 0u) | (p.bold ? protocol::kBranchBold : 0u);
        send_failures_.count(out_.send_branch_point(point));
        report_remaining_ -= p.net_x;
    }
    report_next_ = end;
    reporting_ = report_next_ < record.count;
}

void LearnerService::end_assembly(protocol::AssemblyOutcome outcome,
                                  protocol::AssemblyReason reason, Peg peg, Then then) {
    if (kind_ == RunKind::kProbe) {
        end_approach(protocol::ProbeOutcome::kAborted, reason, peg, then);
        return;
    }
    if (!driver_.done()) {
        driver_.abort();
    }
    if (outcome == protocol::AssemblyOutcome::kInserted) {
        ++inserted_;
        learn();
    }
    const std::uint32_t retract_id = peg == Peg::kWithdraw ? send_retract() : 0;
    window_.add(driver_.record().metrics);
    have_last_ = true;
    last_outcome_ = outcome;
    last_reason_ = reason;
    report(outcome, reason);
    after_end(retract_id, then);
}

void LearnerService::end_approach(protocol::ProbeOutcome outcome, protocol::AssemblyReason reason,
                                  Peg peg, Then then) {
    const std::uint32_t retract_id = peg == Peg::kWithdraw ? send_retract() : 0;
    report_probe(outcome, reason);
    after_end(retract_id, then);
}

void LearnerService::after_end(std::uint32_t retract_id, Then then) {
    move_id_ = 0;  // nothing in flight the learner waits for: its Settled is stale
    ++completed_;
    state_ = SeriesState::kIdle;
    if (then == Then::kCarryOn && retract_id != 0) {
        state_ = SeriesState::kWithdrawing;
        move_id_ = retract_id;  // its Settled begins the next assembly or ends the series
    } else if (then == Then::kCarryOn) {
        carry_on();
    }
}

void LearnerService::probe_step(const lrn::Measurement& m) {
    const ProbeStep step = probe_.step(m);
    if (step.outcome != protocol::ProbeOutcome::kStep) {
        end_approach(step.outcome, step.reason, Peg::kWithdraw, Then::kCarryOn);
        return;
    }
    report_probe(protocol::ProbeOutcome::kStep, protocol::AssemblyReason::kNone);
    send_move(step.next);
}

void LearnerService::report_probe(protocol::ProbeOutcome outcome, protocol::AssemblyReason reason) {
    protocol::ProbeRecord record = probe_.values();
    record.number = assembly_;
    record.outcome = outcome;
    record.reason = reason;
    send_failures_.count(out_.send_probe_record(record));
    const bool result =
        outcome != protocol::ProbeOutcome::kStarted && outcome != protocol::ProbeOutcome::kStep;
    if (result && probe_result_count_ < kMaxProbeApproaches) {
        probe_results_[probe_result_count_++] = record;
    }
}

std::uint32_t LearnerService::send_retract() {
    const std::uint32_t id = take_move_id();
    const lrn::GripCommand up{commanded_.x, settings_.retract_z, commanded_.theta};
    if (!send_failures_.went(out_.send_set_point(grip_set_point(id, up)))) {
        return 0;
    }
    return id;
}

// The servo refused a set point (outside an axis's travel): it holds where it was, still
// running. A refused search move fails the assembly and the series goes on; a refused
// withdraw leaves the peg where it is and ends the series.
void LearnerService::on_move_rejected(const protocol::Abort& abort) {
    if (abort.move_id != move_id_) {
        ++stale_;
        return;
    }
    if (state_ == SeriesState::kMoving) {
        commanded_ = before_;  // where the servo still is: the retract starts there
        end_assembly(protocol::AssemblyOutcome::kFailed, protocol::AssemblyReason::kMoveRejected,
                     Peg::kWithdraw, Then::kCarryOn);
    } else if (state_ == SeriesState::kWithdrawing) {
        stop_between_assemblies(protocol::AssemblyReason::kMoveRejected);
    }
}

void LearnerService::stop_between_assemblies(protocol::AssemblyReason reason) {
    faulted_ = true;
    stopped_between_ = reason;
    state_ = SeriesState::kIdle;
    move_id_ = 0;
}

void LearnerService::check_answer_timeout() {
    const bool awaiting = state_ == SeriesState::kResetting || state_ == SeriesState::kMoving ||
                          state_ == SeriesState::kWithdrawing;
    if (!awaiting || now_ - waiting_since_ < settings_.answer_timeout) {
        return;
    }
    if (state_ == SeriesState::kWithdrawing) {  // no assembly left to end
        stop_between_assemblies(protocol::AssemblyReason::kNoAnswer);
        return;
    }
    faulted_ = true;
    end_assembly(protocol::AssemblyOutcome::kAborted, protocol::AssemblyReason::kNoAnswer,
                 Peg::kLeaveInPlace, Then::kHalt);
}

void LearnerService::await_servo() {
    state_ = SeriesState::kAwaitingServo;
}

void LearnerService::withdraw() {
    move_id_ = send_retract();
    state_ = move_id_ != 0 ? SeriesState::kWithdrawing : SeriesState::kIdle;
}

hal::Status LearnerService::replace_table(const lrn::StateTable& staged, bool* saved) {
    if (running() || finishing_work()) {
        return hal::Status::kNotReady;
    }
    if (staged.size() > table_.capacity()) {
        return hal::Status::kOverflow;
    }
    table_.clear();
    for (std::size_t i = 0; i < staged.size(); ++i) {
        table_.insert_entry(staged.at(i));
    }
    const bool ok = store_ != nullptr && store_->save(table_) == hal::Status::kOk;
    if (store_ != nullptr && !ok) {
        ++save_failures_;
    }
    if (saved != nullptr) {
        *saved = ok;
    }
    return hal::Status::kOk;
}

LearnerStatus LearnerService::status() const {
    LearnerStatus s;
    s.state = state_;
    s.kind = kind_;
    s.series_length = series_length_;
    s.assembly = assembly_;
    s.completed = completed_;
    s.inserted = inserted_;
    s.branch = branch_;
    s.move_id = move_id_;
    s.table_size = table_.size();
    s.table_capacity = table_.capacity();
    s.table_generation = store_ != nullptr ? store_->generation() : 0;
    s.have_last = have_last_;
    s.last_outcome = last_outcome_;
    s.last_reason = last_reason_;
    s.have_window = window_.window(&s.window);
    s.window_assemblies = window_.counted();
    s.probe_results = probe_result_count_;
    s.stale_messages = stale_;
    s.ignored_aborts = ignored_aborts_;
    s.send_failures = send_failures_.total();
    s.save_failures = save_failures_;
    s.states_rejected = states_rejected_;
    s.heartbeats = heartbeat_counter_;
    s.stopped_between = stopped_between_;
    return s;
}

}  // namespace mitpar::firmware::learner

#include "learner/move_driver.hpp"

#include <cmath>

#include "learner/decisions.hpp"

namespace mitpar::learner {

// Appendix D move_driver() as an explicit machine. Slips in the printed code, and what
// is done instead (each has a test in tests/learner/move_driver_test.cpp):
//  1. the x_move_direction == 2 arm of block 5 resets x2_moves twice and never x1_moves,
//     so the next branch point starts with stale first-direction moves (its recorded move
//     and total_x_moves are inflated); here every branch point starts from zero;
//  2. arm "11" moves t_grip by -INCREMENT_IN_T but x_grip by +4·INCREMENT_IN_T: the
//     coupled X goes against the Θ move (arm "5", its mirror, has both negative); here the
//     coupled X always follows the Θ step;
//  3. arm "7" sets x_move_direction = 2 but leaves t_move_direction == 2, so the next call
//     lands in the (2, 2) arms: the second X direction and its first Θ branch are skipped
//     and one rise means failure; here the second X direction gets its whole subtree;
//  4. on a rise, arms "3" and "9" start the Θ moves from the position of the bad X move
//     (and count it in x1_moves) although the text says "the move is undone": the code's
//     way is the default (keep_rejected_steps, config.hpp: it is what chapter 4 measured),
//     the text's is the alternative, where a branch is left from its lowest-force point;
//  5. block 4 (finish) runs before block 5, so an assembly that finishes during a
//     correction never stores that branch point and its moves are missing from
//     sum_of_x_moves, skewing every earlier distance; here the open branch point is closed
//     with the moves made so far;
//  6. sum_of_x_moves is only brought back to zero by insert_new_data, which a failed
//     assembly never calls (no reset is shown); here the record is per assembly;
//  7. arm "12" prints "to" (a typo, harmless).

namespace {

bool finite(const Measurement& m) {
    return std::isfinite(m.fx) && std::isfinite(m.fz) && std::isfinite(m.ftheta) &&
           std::isfinite(m.x) && std::isfinite(m.z) && std::isfinite(m.theta);
}

std::int32_t abs32(std::int32_t v) {
    return v < 0 ? -v : v;
}

}  // namespace

double force_magnitude(double fx, double fz, double ftheta, double torque_arm) {
    const double t = torque_arm * ftheta;
    return std::sqrt(fx * fx + fz * fz + t * t);
}

MoveDriver::MoveDriver(const LearnerConfig& config, const StateTable& table, std::uint64_t seed)
    : config_(config), table_(&table), random_(seed) {
    begin_assembly();
}

ConfigField MoveDriver::begin_assembly() {
    const ConfigField bad = validate(config_);
    record_ = AssemblyRecord{};
    branch_ = SearchBranch::kNone;
    at_ = {};
    have_previous_ = false;
    branch_open_ = false;
    pending_events_ = 0;
    phase_ = bad == ConfigField::kNone ? Phase::kStart : Phase::kInvalid;
    return bad;
}

void MoveDriver::abort() {
    if (phase_ == Phase::kApproach || phase_ == Phase::kSearch || phase_ == Phase::kStart) {
        StepResult ignored;
        if (branch_open_) {
            close_branch_point();
        }
        finish(Outcome::kFailure, Reason::kAborted, ignored);
    }
}

StepResult MoveDriver::step(const Measurement& m) {
    StepResult out;
    if (phase_ == Phase::kInvalid) {
        out.command = {m.x, m.z, m.theta};
        out.events = event::kFailure;
        out.outcome = Outcome::kFailure;
        out.reason = Reason::kInvalidConfig;
        return out;
    }
    if (phase_ == Phase::kDone) {
        return result(out);
    }
    if (!finite(m)) {
        if (branch_open_) {
            close_branch_point();
        }
        finish(Outcome::kFailure, Reason::kInvalidMeasurement, out);
        return result(out);
    }
    if (phase_ == Phase::kStart) {
        origin_ = {m.x, m.z, m.theta};
        z_ = m.z;
        phase_ = Phase::kApproach;
    }
    const double f = force_magnitude(m.fx, m.fz, m.ftheta, config_.torque_arm);

    // Block 4: hit bottom (Z within the largest expected Z error, |Fz| over the finish).
    if (m.z < config_.z_finish_position + config_.largest_z_error &&
        std::fabs(m.fz) > config_.finish_force) {
        if (branch_open_) {
            close_branch_point();  // slip 5
        }
        finish(Outcome::kSuccess, Reason::kReachedBottom, out);
        return result(out);
    }
    return phase_ == Phase::kApproach ? approach(m, f) : search(m, f);
}

StepResult MoveDriver::approach(const Measurement& m, double f) {
    StepResult out;
    // Block 5 / eq. 2.1: the branch point is reached when the limit is met or exceeded.
    if (f >= config_.force_limit) {
        open_branch_point(m, f, out);
        return result(out);
    }
    previous_ = {m.fx, m.fz, m.ftheta, m.z};
    have_previous_ = true;
    z_ -= config_.increment_z;  // block 2
    return result(out);
}

void MoveDriver::open_branch_point(const Measurement& m, double f, StepResult& out) {
    const Sample s{m.fx, m.fz, m.ftheta, m.z};
    StateSample state{m.fx, m.fz, m.ftheta, 0.0, 0.0, 0.0, m.z};
    if (have_previous_) {
        // ΔF/ΔZ over the last NAP increment (signed ΔZ, as Figure 4.1's signs show).
        double dz = m.z - previous_.z;
        if (std::fabs(dz) < 1e-9) {
            dz = -config_.increment_z;
        }
        state.dfx_dz = (m.fx - previous_.fx) / dz;
        state.dfz_dz = (m.fz - previous_.fz) / dz;
        state.dftheta_dz = (m.ftheta - previous_.ftheta) / dz;
    }
    const GripCommand here = command();
    origin_.x = here.x;  // x_position_zero
    origin_.theta = here.theta;
    at_ = {};
    origin_force_ = f;
    origin_sample_ = s;
    moves_here_ = 0;

    open_ = BranchPoint{};
    open_.key = make_key(state, config_.state_set, config_.ranges, config_.flexible_range);
    MoveAdvice advice;
    if (config_.use_experience) {
        advice = best_move(*table_, open_.key, random_);  // block 6
    } else {
        advice.known = table_->find(open_.key) != nullptr;
        advice.direction = random_.plus_or_minus_one();
    }
    // set_directions(): "the first direction in which to move in Θ was always chosen
    // randomly" (§2.4.2), once per X direction.
    open_.first_x_direction = static_cast<std::int8_t>(advice.direction);
    open_.theta_direction_first_x = static_cast<std::int8_t>(random_.plus_or_minus_one());
    open_.theta_direction_second_x = static_cast<std::int8_t>(random_.plus_or_minus_one());
    open_.known = advice.known;
    branch_open_ = true;
    phase_ = Phase::kSearch;
    out.events |= event::kBranchPoint;

    AssemblyMetrics& metrics = record_.metrics;
    ++metrics.branch_points;
    ++metrics.states_visited;
    metrics.new_states += advice.known ? 0 : 1;

    if (config_.bold_move && config_.use_experience && advice.known) {
        const BoldCorrection bold = bold_correction(advice.mean(), config_);
        if (bold.x_increments != 0) {
            // Test10: the whole correction at once. It becomes the new origin, so that a
            // search still needed afterwards undoes only its own moves.
            open_.bold = true;
            open_.net_x = bold.x_increments;
            open_.net_theta = bold.theta_increments;
            origin_.x += bold.x_increments * config_.increment_x +
                         bold.theta_increments * config_.x_theta_coupling * config_.increment_theta;
            origin_.theta += bold.theta_increments * config_.increment_theta;
            metrics.total_x_moves += static_cast<std::uint32_t>(abs32(bold.x_increments));
            metrics.total_theta_moves += static_cast<std::uint32_t>(abs32(bold.theta_increments));
            branch_ = SearchBranch::kBold;
            out.events |= event::kBoldMove;
            return;
        }
    }
    start_branch(SearchBranch::kX1, {}, f, s);  // block 3
}

StepResult MoveDriver::search(const Measurement& m, double f) {
    StepResult out;
    const Sample s{m.fx, m.fz, m.ftheta, m.z};
    const double release = config_.hysteresis ? config_.lower_force_limit : config_.force_limit;
    if (f < release) {
        resolve(at_, s, out);
        return result(out);
    }
    if (branch_ == SearchBranch::kBold) {
        // Still over the limit after the bold move: search from here, first towards the
        // stored correction.
        origin_force_ = f;
        origin_sample_ = s;
        start_branch(SearchBranch::kX1, {}, f, s);
        return result(out);
    }
    if (moves_here_ >= config_.max_moves_per_branch_point) {
        fail(Reason::kMoveLimit, out);
        return result(out);
    }
    if (f < best_force_) {
        // The forces fell: this is the branch's best point, keep going the same way.
        start_branch(branch_, at_, f, s);
    } else if (config_.hysteresis && best_force_ < config_.force_limit) {
        // Test4: the lower limit could not be reached; "the system did the best it could
        // and continued the assembly" from the lowest-force point.
        move_to(best_);
        resolve(best_, best_sample_, out);
        out.events |= event::kBestEffort;
    } else {
        advance_branch(f, s, out);
    }
    return result(out);
}

MoveDriver::Offsets MoveDriver::branch_step() const {
    const std::int32_t x1 = open_.first_x_direction;
    const std::int32_t ta = open_.theta_direction_first_x;
    const std::int32_t tb = open_.theta_direction_second_x;
    switch (branch_) {
        case SearchBranch::kX1:
            return {x1, 0};
        case SearchBranch::kX1ThetaA:
            return {0, ta};
        case SearchBranch::kX1ThetaB:
            return {0, -ta};
        case SearchBranch::kX2:
            return {-x1, 0};
        case SearchBranch::kX2ThetaA:
            return {0, tb};
        case SearchBranch::kX2ThetaB:
            return {0, -tb};
        case SearchBranch::kNone:
        case SearchBranch::kBold:
            break;
    }
    return {};
}

void MoveDriver::start_branch(SearchBranch branch, Offsets from, double from_force,
                              const Sample& from_sample) {
    branch_ = branch;
    best_ = from;
    best_force_ = from_force;
    best_sample_ = from_sample;
    const Offsets d = branch_step();
    move_to({from.x + d.x, from.t + d.t});
    ++moves_here_;
}

// Figure 2.6, depth first: X1, X1+ΘA, X1+ΘB, X2, X2+ΘA', X2+ΘB', then failure. The second
// X direction starts from the origin. A Θ branch starts from the end of its X branch: where
// the rejected step left the peg (keep_rejected_steps, Appendix D) or the X branch's best
// point (the text); ΘB from where ΘA turned round, or from that same point.
void MoveDriver::advance_branch(double force, const Sample& sample, StepResult& out) {
    out.events |= event::kBranchAbandoned;
    const bool keep = config_.keep_rejected_steps;
    switch (branch_) {
        case SearchBranch::kX1:
        case SearchBranch::kX2:
            node_ = keep ? at_ : best_;
            node_force_ = keep ? force : best_force_;
            node_sample_ = keep ? sample : best_sample_;
            start_branch(
                branch_ == SearchBranch::kX1 ? SearchBranch::kX1ThetaA : SearchBranch::kX2ThetaA,
                node_, node_force_, node_sample_);
            return;
        case SearchBranch::kX1ThetaA:
        case SearchBranch::kX2ThetaA: {
            const SearchBranch next = branch_ == SearchBranch::kX1ThetaA ? SearchBranch::kX1ThetaB
                                                                         : SearchBranch::kX2ThetaB;
            if (keep) {
                start_branch(next, at_, force, sample);
            } else {
                start_branch(next, node_, node_force_, node_sample_);
            }
            return;
        }
        case SearchBranch::kX1ThetaB:
            start_branch(SearchBranch::kX2, {}, origin_force_, origin_sample_);
            return;
        case SearchBranch::kX2ThetaB:
        case SearchBranch::kNone:
        case SearchBranch::kBold:
            break;
    }
    fail(Reason::kSearchExhausted, out);
}

void MoveDriver::move_to(Offsets target) {
    record_.metrics.total_x_moves += static_cast<std::uint32_t>(abs32(target.x - at_.x));
    record_.metrics.total_theta_moves += static_cast<std::uint32_t>(abs32(target.t - at_.t));
    at_ = target;
}

void MoveDriver::resolve(Offsets at, const Sample& sample, StepResult& out) {
    at_ = at;
    close_branch_point();
    previous_ = sample;
    have_previous_ = true;
    branch_ = SearchBranch::kNone;
    phase_ = Phase::kApproach;
    z_ -= config_.increment_z;  // back to block 2
    out.events |= event::kBranchResolved;
}

void MoveDriver::fail(Reason reason, StepResult& out) {
    move_to({});  // undo the search at this branch point
    close_branch_point();
    finish(Outcome::kFailure, reason, out);
}

void MoveDriver::close_branch_point() {
    open_.net_x += at_.x;
    open_.net_theta += at_.t;
    record_.total_net_x += open_.net_x;
    record_.metrics.necessary_x_moves = static_cast<std::uint32_t>(abs32(record_.total_net_x));
    if (record_.count < kMaxBranchPoints) {
        record_.points[record_.count++] = open_;
    } else {
        ++record_.dropped;
        pending_events_ |= event::kRecordOverflow;
    }
    branch_open_ = false;
}

void MoveDriver::finish(Outcome outcome, Reason reason, StepResult& out) {
    phase_ = Phase::kDone;
    branch_ = SearchBranch::kNone;
    record_.metrics.outcome = outcome;
    record_.metrics.reason = reason;
    out.events |= outcome == Outcome::kSuccess ? event::kSuccess : event::kFailure;
}

GripCommand MoveDriver::command() const {
    // Each Θ step carries its coupled X (x_grip += 4·t_direction·INCREMENT_IN_T).
    return {origin_.x + at_.x * config_.increment_x +
                at_.t * config_.x_theta_coupling * config_.increment_theta,
            z_, origin_.theta + at_.t * config_.increment_theta};
}

StepResult MoveDriver::result(StepResult out) {
    out.command = command();
    out.events |= pending_events_;
    pending_events_ = 0;
    out.branch = branch_;
    out.outcome = record_.metrics.outcome;
    out.reason = record_.metrics.reason;
    return out;
}

}  // namespace mitpar::learner

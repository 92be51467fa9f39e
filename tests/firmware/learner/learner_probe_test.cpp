// The learner's §4.1 probe: approaches started like assemblies, stepped down the NAP to the
// force limit, each result computed from exactly the Settled messages force_io sent.
#include <gtest/gtest.h>

#include <cmath>

#include "firmware/learner/learner_service.hpp"
#include "tests/firmware/learner/learner_rig.hpp"

namespace mitpar::firmware::learner {
namespace {

namespace lrn = mitpar::learner;
using fixture::count_outcome;
using fixture::Rig;

// The toy hole pushes back 200·(X - goal)·depth: with the hole 0.05 in off, the limit
// (eq. 2.1, Fθ = -Fx/2: 1.118·|Fx| >= 2) comes 0.18 in under the mouth.
constexpr double kGoal = 0.05;

struct ProbeRig : Rig {
    ProbeRig() {
        out.on_probe_started = [this](std::uint32_t) { goal = kGoal; };
    }
    // What force_io answered to set point `i` (the rig's pump feeds exactly this).
    protocol::Settled fed(std::size_t i) const {
        return fixture::toy_settled(out.set_points[i], goal);
    }
};

TEST(LearnerProbe, EachApproachStartsLikeAnAssemblyAndEndsAtTheForceLimit) {
    ProbeRig rig;
    ServiceSettings settings;
    settings.retract_z = 1.5;
    rig.service.set_settings(settings);
    ASSERT_EQ(rig.service.probe(3), hal::Status::kOk);
    EXPECT_TRUE(rig.service.running());
    EXPECT_EQ(rig.service.status().kind, RunKind::kProbe);
    ASSERT_EQ(rig.out.probes.size(), 1u);
    EXPECT_EQ(rig.out.probes[0].outcome, protocol::ProbeOutcome::kStarted);
    EXPECT_EQ(rig.out.offset_requests.size(), 1u);
    EXPECT_TRUE(rig.out.set_points.empty());  // nothing moves before the sensor is zeroed
    rig.pump();
    EXPECT_FALSE(rig.service.running());
    EXPECT_TRUE(rig.out.records.empty());  // no assembly, nothing learned
    EXPECT_EQ(rig.table->size(), 0u);
    EXPECT_EQ(rig.out.offset_requests.size(), 3u);
    EXPECT_EQ(count_outcome(rig.out.probes, protocol::ProbeOutcome::kStarted), 3u);

    const auto results = rig.out.probe_results();
    ASSERT_EQ(results.size(), 3u);
    ASSERT_EQ(rig.service.status().probe_results, 3u);
    const double inc = fixture::toy_config().increment_z;
    std::size_t at = 0;  // the approach's start move in set_points
    for (std::size_t k = 0; k < results.size(); ++k) {
        const protocol::ProbeRecord& r = results[k];
        EXPECT_EQ(r.number, k + 1);
        EXPECT_EQ(r.outcome, protocol::ProbeOutcome::kReachedLimit);
        EXPECT_EQ(r.reason, protocol::AssemblyReason::kNone);
        EXPECT_EQ(rig.service.probe_result(k), r);
        // The start pose, then one increment_z at a time down the NAP from it, then the
        // withdraw straight up.
        EXPECT_FLOAT_EQ(rig.out.set_points[at].grip_z_in, 1.0F);
        for (std::uint32_t s = 1; s <= r.step; ++s) {
            EXPECT_NEAR(rig.out.set_points[at + s].grip_z_in, 1.0 - s * inc, 1e-6);
        }
        const std::size_t last = at + r.step;
        const protocol::SetPoint& retract = rig.out.set_points[last + 1];
        EXPECT_FLOAT_EQ(retract.grip_z_in, 1.5F);
        EXPECT_FLOAT_EQ(retract.grip_x_in, rig.out.set_points[last].grip_x_in);

        // The record is the last Settled and its change over the last increment.
        const protocol::Settled now = rig.fed(last);
        const protocol::Settled before = rig.fed(last - 1);
        const double dz = static_cast<double>(rig.out.set_points[last].grip_z_in) -
                          rig.out.set_points[last - 1].grip_z_in;
        EXPECT_FLOAT_EQ(r.fx, now.mean.fx);
        EXPECT_FLOAT_EQ(r.fz, now.mean.fz);
        EXPECT_FLOAT_EQ(r.ftheta, now.mean.my);
        EXPECT_FLOAT_EQ(r.z_in, rig.out.set_points[last].grip_z_in);
        // (dz from the set points' float Z; the service has the commanded doubles.)
        const auto near = [](double got, double want) {
            EXPECT_NEAR(got, want, 1e-5 * std::fabs(want) + 1e-9);
        };
        near(r.dfx_dz, (now.mean.fx - before.mean.fx) / dz);
        near(r.dfz_dz, (now.mean.fz - before.mean.fz) / dz);
        near(r.dftheta_dz, (now.mean.my - before.mean.my) / dz);
        EXPECT_GE(lrn::force_magnitude(r.fx, r.fz, r.ftheta, 1.0), 2.0);
        EXPECT_LT(lrn::force_magnitude(before.mean.fx, before.mean.fz, before.mean.my, 1.0), 2.0);
        EXPECT_LT(r.fx, 0.0);  // the hole is to the +X side: pushed back towards -X
        EXPECT_GT(r.dfx_dz, 0.0);
        at = last + 2;
    }
    EXPECT_EQ(at, rig.out.set_points.size());
    // One kStep per increment that settled under the limit, numbered as it went.
    EXPECT_EQ(count_outcome(rig.out.probes, protocol::ProbeOutcome::kStep), 3u * results[0].step);
    EXPECT_EQ(rig.out.probes[1].outcome, protocol::ProbeOutcome::kStep);
    EXPECT_EQ(rig.out.probes[1].step, 0u);
    EXPECT_FLOAT_EQ(rig.out.probes[1].z_in, 1.0F);
}

TEST(LearnerProbe, TheServosReportedPoseIsTheMeasurement) {
    ProbeRig rig;
    ASSERT_EQ(rig.service.probe(1), hal::Status::kOk);
    rig.pump(1);  // offsets: the start move is out
    const protocol::SetPoint start = rig.out.set_points.back();
    rig.service.on_servo_status(fixture::servo_report(start.move_id, 0.03F, 0.996F, 0.002F));
    rig.pump(1);
    const protocol::ProbeRecord first = rig.out.probes.back();
    EXPECT_EQ(first.outcome, protocol::ProbeOutcome::kStep);
    EXPECT_FLOAT_EQ(first.x_in, 0.03F);
    EXPECT_FLOAT_EQ(first.z_in, 0.996F);
    EXPECT_FLOAT_EQ(first.theta_rad, 0.002F);
    // The NAP runs from where the servo put the peg, like an assembly's.
    const protocol::SetPoint next = rig.out.set_points.back();
    EXPECT_FLOAT_EQ(next.grip_x_in, 0.03F);
    EXPECT_FLOAT_EQ(next.grip_theta_rad, 0.002F);
    EXPECT_NEAR(next.grip_z_in, 0.996 - fixture::toy_config().increment_z, 1e-6);
    // The next report for this move gives ΔZ from the measured Zs.
    rig.service.on_servo_status(fixture::servo_report(next.move_id, 0.03F, 0.9F, 0.002F));
    rig.pump(1);
    EXPECT_FLOAT_EQ(rig.out.probes.back().z_in, 0.9F);
    rig.pump();
    EXPECT_EQ(rig.out.probe_results().size(), 1u);
}

TEST(LearnerProbe, GivesUpAfterTheTravelAndWithdraws) {
    Rig rig;  // the hole centred under the peg: no force at all
    rig.goal = 0.0;
    ServiceSettings settings;
    settings.probe_travel = 0.35;  // three increments of 0.1
    rig.service.set_settings(settings);
    ASSERT_EQ(rig.service.probe(1), hal::Status::kOk);
    rig.pump();
    const auto results = rig.out.probe_results();
    ASSERT_EQ(results.size(), 1u);
    EXPECT_EQ(results[0].outcome, protocol::ProbeOutcome::kGaveUp);
    EXPECT_EQ(results[0].step, 3u);
    EXPECT_NEAR(results[0].z_in, 0.7, 1e-6);
    ASSERT_EQ(rig.out.set_points.size(), 5u);  // start, three increments, the withdraw
    EXPECT_FLOAT_EQ(rig.out.set_points.back().grip_z_in, 1.0F);
    EXPECT_FALSE(rig.service.running());
}

TEST(LearnerProbe, ProbeAndSeriesExcludeEachOther) {
    Rig rig;
    EXPECT_EQ(rig.service.probe(0), hal::Status::kInvalidArgument);
    EXPECT_EQ(rig.service.probe(kMaxProbeApproaches + 1), hal::Status::kInvalidArgument);
    EXPECT_TRUE(rig.out.probes.empty());
    ASSERT_EQ(rig.service.probe(kMaxProbeApproaches), hal::Status::kOk);
    EXPECT_EQ(rig.service.start(1), hal::Status::kNotReady);
    EXPECT_EQ(rig.service.probe(1), hal::Status::kNotReady);
    EXPECT_TRUE(rig.out.records.empty());
    EXPECT_TRUE(rig.service.stop());

    ASSERT_EQ(rig.service.start(2), hal::Status::kOk);
    const std::size_t probes = rig.out.probes.size();
    EXPECT_EQ(rig.service.probe(1), hal::Status::kNotReady);
    EXPECT_EQ(rig.out.probes.size(), probes);
    EXPECT_EQ(rig.service.status().kind, RunKind::kSeries);
}

// An overload ends the approach as it ends an assembly: the servo tripped, the withdraw
// waits for its reset, and the probe goes on with the next approach.
TEST(LearnerProbe, OverloadAbortsTheApproachAndTheProbeGoesOnAfterTheServoReset) {
    ProbeRig rig;
    ASSERT_EQ(rig.service.probe(2), hal::Status::kOk);
    rig.pump(4);
    const protocol::ProbeRecord last_step = rig.out.probes.back();
    rig.out.pending.clear();  // force_io aborted instead of settling
    protocol::Abort abort;
    abort.reason = protocol::AbortReason::kForceOverload;
    rig.service.on_abort(abort);
    auto results = rig.out.probe_results();
    ASSERT_EQ(results.size(), 1u);
    EXPECT_EQ(results[0].outcome, protocol::ProbeOutcome::kAborted);
    EXPECT_EQ(results[0].reason, protocol::AssemblyReason::kForceOverload);
    EXPECT_EQ(results[0].step, last_step.step);  // the values are the last settled step's
    EXPECT_FLOAT_EQ(results[0].z_in, last_step.z_in);
    EXPECT_EQ(rig.service.status().state, SeriesState::kAwaitingServo);

    protocol::ServoStatus reset;
    reset.trip_resets = 1;
    reset.amplifiers_enabled = 0x3F;
    const std::size_t sent = rig.out.set_points.size();
    rig.service.on_servo_status(reset);
    ASSERT_EQ(rig.out.set_points.size(), sent + 1);
    EXPECT_FLOAT_EQ(rig.out.set_points.back().grip_z_in, 1.0F);  // the withdraw
    rig.pump();
    results = rig.out.probe_results();
    ASSERT_EQ(results.size(), 2u);
    EXPECT_EQ(results[1].number, 2u);
    EXPECT_EQ(results[1].outcome, protocol::ProbeOutcome::kReachedLimit);
    EXPECT_FALSE(rig.service.running());
}

TEST(LearnerProbe, FaultsStopAndTimeoutsEndTheProbe) {
    {
        ProbeRig rig;
        ASSERT_EQ(rig.service.probe(5), hal::Status::kOk);
        rig.pump(3);
        rig.out.pending.clear();
        protocol::Abort abort;
        abort.reason = protocol::AbortReason::kSensorFault;
        rig.service.on_abort(abort);
        EXPECT_FALSE(rig.service.running());
        const auto results = rig.out.probe_results();
        ASSERT_EQ(results.size(), 1u);
        EXPECT_EQ(results[0].reason, protocol::AssemblyReason::kSensorFault);
        EXPECT_FLOAT_EQ(rig.out.set_points.back().grip_z_in, 1.0F);  // withdrawn
        rig.service.tick(0);
        EXPECT_EQ(rig.out.heartbeats.back().flags, protocol::kHeartbeatFaulted);
    }
    {
        ProbeRig rig;
        ASSERT_EQ(rig.service.probe(5), hal::Status::kOk);
        rig.pump(3);
        EXPECT_TRUE(rig.service.stop());
        const auto results = rig.out.probe_results();
        ASSERT_EQ(results.size(), 1u);
        EXPECT_EQ(results[0].outcome, protocol::ProbeOutcome::kAborted);
        EXPECT_EQ(results[0].reason, protocol::AssemblyReason::kOperator);
        EXPECT_FALSE(rig.service.running());
    }
    {
        ProbeRig rig;
        rig.service.tick(0);
        ASSERT_EQ(rig.service.probe(5), hal::Status::kOk);
        rig.pump(3);
        rig.out.pending.clear();  // nobody answers the move
        rig.service.tick(rig.service.settings().answer_timeout);
        const auto results = rig.out.probe_results();
        ASSERT_EQ(results.size(), 1u);
        EXPECT_EQ(results[0].reason, protocol::AssemblyReason::kNoAnswer);
        EXPECT_FALSE(rig.service.running());
    }
}

TEST(LearnerProbe, AFailedOffsetResetAbortsOnlyThatApproach) {
    ProbeRig rig;
    ASSERT_EQ(rig.service.probe(2), hal::Status::kOk);
    rig.out.pending.clear();
    rig.service.on_offsets_reset(protocol::OffsetResult::kFailed);
    auto results = rig.out.probe_results();
    ASSERT_EQ(results.size(), 1u);
    EXPECT_EQ(results[0].outcome, protocol::ProbeOutcome::kAborted);
    EXPECT_EQ(results[0].reason, protocol::AssemblyReason::kOffsetResetFailed);
    EXPECT_TRUE(rig.out.set_points.empty());
    EXPECT_EQ(rig.out.offset_requests.size(), 2u);  // the next approach asks again
    rig.pump();
    results = rig.out.probe_results();
    ASSERT_EQ(results.size(), 2u);
    EXPECT_EQ(results[1].outcome, protocol::ProbeOutcome::kReachedLimit);
}

}  // namespace
}  // namespace mitpar::firmware::learner

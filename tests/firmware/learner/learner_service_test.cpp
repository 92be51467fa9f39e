#include "firmware/learner/learner_service.hpp"

#include <gtest/gtest.h>

#include "learner/backtracking.hpp"
#include "learner/move_driver.hpp"
#include "tests/firmware/learner/learner_rig.hpp"

namespace mitpar::firmware::learner {
namespace {

namespace lrn = mitpar::learner;
using fixture::count_outcome;
using fixture::Rig;
using fixture::TestTable;

TEST(LearnerService, SeriesRunsToCompletionAndTheTableGrows) {
    Rig rig;
    std::vector<std::size_t> table_sizes;
    rig.out.on_started = [&](std::uint32_t) {
        table_sizes.push_back(rig.table->size());
        rig.goal = fixture::draw_goal(rig.errors);
    };
    ASSERT_EQ(rig.service.start(40), hal::Status::kOk);
    rig.pump();
    EXPECT_FALSE(rig.service.running());

    const auto results = rig.out.results();
    ASSERT_EQ(results.size(), 40u);
    ASSERT_EQ(table_sizes.size(), 40u);
    std::uint32_t branch_points = 0;
    for (std::size_t i = 0; i < results.size(); ++i) {
        EXPECT_EQ(results[i].number, i + 1);
        branch_points += results[i].branch_points;
    }
    EXPECT_GE(count_outcome(results, protocol::AssemblyOutcome::kInserted), 36u);
    EXPECT_EQ(rig.out.branch_points.size(), branch_points);
    // Learning only adds states; it had something to learn.
    for (std::size_t i = 1; i < table_sizes.size(); ++i) {
        EXPECT_GE(table_sizes[i], table_sizes[i - 1]);
    }
    EXPECT_GT(rig.table->size(), table_sizes[5]);

    const LearnerStatus s = rig.service.status();
    EXPECT_EQ(s.completed, 40u);
    EXPECT_EQ(s.assembly, 40u);
    EXPECT_EQ(s.table_generation, s.inserted);  // one save per inserted peg
    EXPECT_TRUE(s.have_window);

    // What is on the memory board is the table, exactly.
    TestTable loaded;
    ASSERT_EQ(rig.store.load(loaded), hal::Status::kOk);
    std::string a(64 * 1024, '\0');
    a.resize(lrn::dump_table_text(loaded, a.data(), a.size()).bytes);
    EXPECT_EQ(a, rig.table_text());
}

TEST(LearnerService, AFullTableRejectsNewStatesAndTheSeriesGoesOn) {
    Rig rig;
    // Full with states no measurement falls in (indices far outside every range).
    for (std::size_t i = 0; rig.table->size() < rig.table->capacity(); ++i) {
        lrn::StateKey key;
        key.count = 5;
        key.index = {static_cast<std::int16_t>(1000 + i), 1000, 1000, 1000, 1000};
        ASSERT_EQ(rig.table->record_distance(key, 1), lrn::TableStatus::kOk);
    }
    const std::size_t capacity = rig.table->capacity();
    rig.out.on_started = [&](std::uint32_t) { rig.goal = fixture::draw_goal(rig.errors); };
    ASSERT_EQ(rig.service.start(20), hal::Status::kOk);
    rig.pump();
    EXPECT_FALSE(rig.service.running());
    EXPECT_EQ(rig.out.results().size(), 20u);
    const LearnerStatus s = rig.service.status();
    EXPECT_EQ(s.completed, 20u);
    EXPECT_GT(s.inserted, 0u);
    EXPECT_GT(s.states_rejected, 0u);  // what did not fit is counted, not stored
    EXPECT_EQ(s.table_size, capacity);
    EXPECT_EQ(s.table_capacity, capacity);
    EXPECT_EQ(rig.table->size(), capacity);
}

// The service adds nothing to the algorithm: the same seeds through MoveDriver and
// backtrack() directly, with the same float rounding the messages impose, learn the
// same table.
TEST(LearnerService, LearnsExactlyWhatTheLibraryLearns) {
    Rig rig(11);
    ServiceSettings settings;
    settings.seed = 5;
    rig.service.set_settings(settings);
    ASSERT_EQ(rig.service.start(25), hal::Status::kOk);
    rig.pump();

    TestTable reference;
    lrn::Random errors(11);
    for (std::uint32_t k = 1; k <= 25; ++k) {
        const double goal = fixture::draw_goal(errors);
        lrn::MoveDriver driver(fixture::toy_config(), reference, seed_for(5, k));
        lrn::GripCommand c{settings.start_x, settings.start_z, settings.start_theta};
        for (int step = 0; step < 5000 && !driver.done(); ++step) {
            protocol::SetPoint sp;
            sp.grip_x_in = static_cast<float>(c.x);
            sp.grip_z_in = static_cast<float>(c.z);
            sp.grip_theta_rad = static_cast<float>(c.theta);
            const protocol::Settled s = fixture::toy_settled(sp, goal);
            lrn::Measurement m{s.mean.fx, s.mean.fz, s.mean.my, c.x, c.z, c.theta};
            c = driver.step(m).command;
        }
        ASSERT_TRUE(driver.done());
        lrn::backtrack(driver.record(), reference);
    }
    std::string expected(64 * 1024, '\0');
    expected.resize(lrn::dump_table_text(reference, expected.data(), expected.size()).bytes);
    EXPECT_FALSE(expected.empty());
    EXPECT_EQ(rig.table_text(), expected);
}

TEST(LearnerService, BranchPointRecordsCarryTheStoredDistances) {
    Rig rig;
    ASSERT_EQ(rig.service.start(15), hal::Status::kOk);
    rig.pump();
    std::size_t at = 0;
    bool saw_inserted_with_points = false;
    for (const auto& r : rig.out.results()) {
        std::int32_t net = 0;
        for (std::uint32_t i = 0; i < r.branch_points; ++i) {
            const protocol::BranchPointRecord& p = rig.out.branch_points[at + i];
            EXPECT_EQ(p.assembly, r.number);
            EXPECT_EQ(p.index, i);
            net += p.net_x;
        }
        // Backtracking: point i's distance is the net X from it to the end.
        std::int32_t remaining = net;
        for (std::uint32_t i = 0; i < r.branch_points; ++i) {
            const protocol::BranchPointRecord& p = rig.out.branch_points[at + i];
            if (r.outcome == protocol::AssemblyOutcome::kInserted) {
                saw_inserted_with_points = true;
                EXPECT_EQ(p.distance, remaining);
                lrn::StateKey key;
                key.count = static_cast<std::uint8_t>(p.key_count);
                for (std::size_t k = 0; k < protocol::kBranchKeySlots; ++k) {
                    key.index[k] = static_cast<std::int16_t>(p.key[k]);
                }
                EXPECT_NE(rig.table->find(key), nullptr);
            }
            remaining -= p.net_x;
        }
        at += r.branch_points;
    }
    EXPECT_EQ(at, rig.out.branch_points.size());
    EXPECT_TRUE(saw_inserted_with_points);
}

TEST(LearnerService, EachAssemblyIsAnnouncedThenResetThenStartsAtTheStartPose) {
    Rig rig;
    ServiceSettings settings;
    settings.start_x = 0.01;
    settings.start_z = 0.9;
    rig.service.set_settings(settings);
    ASSERT_EQ(rig.service.start(2), hal::Status::kOk);
    ASSERT_EQ(rig.out.records.size(), 1u);
    EXPECT_EQ(rig.out.records[0].outcome, protocol::AssemblyOutcome::kStarted);
    EXPECT_EQ(rig.out.records[0].number, 1u);
    EXPECT_EQ(rig.out.offset_requests, std::vector<std::uint32_t>{1});
    EXPECT_TRUE(rig.out.set_points.empty());  // nothing moves before the sensor is zeroed
    EXPECT_EQ(rig.service.status().state, SeriesState::kResetting);

    rig.pump(1);
    ASSERT_EQ(rig.out.set_points.size(), 1u);
    EXPECT_FLOAT_EQ(rig.out.set_points[0].grip_x_in, 0.01F);
    EXPECT_FLOAT_EQ(rig.out.set_points[0].grip_z_in, 0.9F);
    EXPECT_EQ(rig.out.set_points[0].frame, protocol::SetPointFrame::kGrip);
    EXPECT_EQ(rig.service.status().state, SeriesState::kMoving);
}

TEST(LearnerService, SettledForAStaleMoveIdIsCountedAndIgnored) {
    Rig rig;
    ASSERT_EQ(rig.service.start(1), hal::Status::kOk);
    rig.pump(3);  // offsets, start move, first NAP step
    const std::size_t sent = rig.out.set_points.size();
    ASSERT_GE(sent, 2u);
    const protocol::SetPoint old = rig.out.set_points[sent - 2];
    const protocol::SetPoint current = rig.out.set_points[sent - 1];

    rig.service.on_settled(fixture::toy_settled(old, rig.goal));
    protocol::SetPoint future = current;
    future.move_id = current.move_id + 5;
    rig.service.on_settled(fixture::toy_settled(future, rig.goal));
    EXPECT_EQ(rig.out.set_points.size(), sent);  // no step was taken
    EXPECT_EQ(rig.service.status().stale_messages, 2u);
    EXPECT_EQ(rig.service.status().move_id, current.move_id);

    rig.pump();  // the real answer still drives the assembly to its end
    ASSERT_EQ(rig.out.results().size(), 1u);
    EXPECT_EQ(rig.service.status().stale_messages, 2u);
    // The series ended with its withdraw settled.
    EXPECT_FALSE(rig.service.running());
    EXPECT_FLOAT_EQ(rig.out.set_points.back().grip_z_in, 1.0F);
}

TEST(LearnerService, OffsetAnswerOutsideAResetIsStale) {
    Rig rig;
    rig.service.on_offsets_reset(protocol::OffsetResult::kOk);
    EXPECT_TRUE(rig.out.set_points.empty());
    EXPECT_EQ(rig.service.status().stale_messages, 1u);
}

// An overload trips the servo (amplifiers off, latched): the withdraw waits until the servo
// has been seen tripped and then running again (the operator's `reset`), and the series
// goes on after it.
TEST(LearnerService, OverloadAbortWithdrawsOnceTheServoIsResetAndTheSeriesGoesOn) {
    Rig rig;
    ServiceSettings settings;
    settings.retract_z = 1.5;
    rig.service.set_settings(settings);
    ASSERT_EQ(rig.service.start(3), hal::Status::kOk);
    rig.pump(6);
    const protocol::SetPoint last = rig.out.set_points.back();
    const std::size_t sent = rig.out.set_points.size();
    rig.out.pending.clear();  // force_io aborted instead of settling

    protocol::Abort abort;
    abort.reason = protocol::AbortReason::kForceOverload;
    abort.component = protocol::Component::kFz;
    abort.move_id = last.move_id;
    rig.service.on_abort(abort);
    const auto results = rig.out.results();
    ASSERT_EQ(results.size(), 1u);
    EXPECT_EQ(results[0].outcome, protocol::AssemblyOutcome::kAborted);
    EXPECT_EQ(results[0].reason, protocol::AssemblyReason::kForceOverload);
    EXPECT_TRUE(rig.service.running());
    EXPECT_EQ(rig.service.status().state, SeriesState::kAwaitingServo);

    protocol::ServoStatus up;
    up.amplifiers_enabled = 0x3F;
    rig.service.on_servo_status(up);  // from before the trip: not yet a reset servo
    protocol::ServoStatus down;
    down.amplifiers_enabled = 0;  // tripped: amplifiers off
    rig.service.on_servo_status(down);
    rig.service.on_abort(abort);  // the overload seen again meanwhile: still waiting
    EXPECT_EQ(rig.out.set_points.size(), sent);
    EXPECT_EQ(rig.service.status().state, SeriesState::kAwaitingServo);
    protocol::ServoStatus reset = up;
    reset.trip_resets = 1;
    reset.amplifiers_enabled = 0;  // reset, but not yet enabled by the next heartbeat
    rig.service.on_servo_status(reset);
    EXPECT_EQ(rig.out.set_points.size(), sent);

    reset.amplifiers_enabled = 0x3F;
    rig.service.on_servo_status(reset);  // reset and enabled: withdraw now
    ASSERT_EQ(rig.out.set_points.size(), sent + 1);
    const protocol::SetPoint retract = rig.out.set_points.back();
    EXPECT_GT(retract.move_id, last.move_id);
    EXPECT_FLOAT_EQ(retract.grip_z_in, 1.5F);
    EXPECT_FLOAT_EQ(retract.grip_x_in, last.grip_x_in);
    EXPECT_FLOAT_EQ(retract.grip_theta_rad, last.grip_theta_rad);
    EXPECT_EQ(rig.service.status().state, SeriesState::kWithdrawing);

    rig.pump(1);  // the retract's Settled
    EXPECT_EQ(rig.out.records.back().outcome, protocol::AssemblyOutcome::kStarted);
    EXPECT_EQ(rig.out.records.back().number, 2u);
    rig.pump();
    EXPECT_EQ(rig.out.results().size(), 3u);
}

// A peg wedged in the hole overloads every withdraw: after kMaxWithdrawOverloads the
// learner stops the series there, amplifiers off, instead of asking for resets for ever.
TEST(LearnerService, AWithdrawThatKeepsOverloadingStopsTheSeriesThere) {
    Rig rig;
    ASSERT_EQ(rig.service.start(3), hal::Status::kOk);
    rig.pump(6);
    protocol::Abort overload = rig.abort_instead_of_settling(protocol::AbortReason::kForceOverload);
    rig.service.on_abort(overload);  // the assembly's own overload: not a withdraw's
    for (std::uint32_t withdraw = 1; withdraw <= kMaxWithdrawOverloads; ++withdraw) {
        ASSERT_EQ(rig.service.status().state, SeriesState::kAwaitingServo);
        rig.service.on_abort(overload);  // seen again while waiting: counts nothing
        rig.reset_servo();
        ASSERT_EQ(rig.service.status().state, SeriesState::kWithdrawing) << withdraw;
        overload = rig.abort_instead_of_settling(protocol::AbortReason::kForceOverload);
        rig.service.on_abort(overload);  // the retract's
    }
    const LearnerStatus s = rig.service.status();
    EXPECT_EQ(s.state, SeriesState::kIdle);
    EXPECT_EQ(s.stopped_between, protocol::AssemblyReason::kForceOverload);
    const std::size_t sent = rig.out.set_points.size();
    rig.reset_servo();
    EXPECT_EQ(rig.out.set_points.size(), sent);  // no more withdraws
    EXPECT_EQ(rig.out.results().size(), 1u);
}

// Withdraws that overloaded but then settled do not count against the next assembly's.
TEST(LearnerService, ASettledWithdrawForgetsItsOverloads) {
    Rig rig;
    ASSERT_EQ(rig.service.start(3), hal::Status::kOk);
    for (int assembly = 1; assembly <= 3; ++assembly) {
        rig.pump(6);
        rig.service.on_abort(rig.abort_instead_of_settling(protocol::AbortReason::kForceOverload));
        for (std::uint32_t withdraw = 1; withdraw <= kMaxWithdrawOverloads; ++withdraw) {
            rig.reset_servo();
            ASSERT_EQ(rig.service.status().state, SeriesState::kWithdrawing);
            if (withdraw < kMaxWithdrawOverloads) {
                rig.service.on_abort(
                    rig.abort_instead_of_settling(protocol::AbortReason::kForceOverload));
            }
        }
        rig.pump(1);  // the last withdraw settles
    }
    EXPECT_EQ(rig.out.results().size(), 3u);
    EXPECT_EQ(rig.service.status().stopped_between, protocol::AssemblyReason::kNone);
}

// The servo refused a search move (outside an axis's travel): the assembly fails, the
// retract starts from the last pose the servo accepted, and the series goes on.
TEST(LearnerService, ARefusedMoveFailsTheAssemblyAndRetractsFromTheLastAcceptedPose) {
    Rig rig;
    ASSERT_EQ(rig.service.start(2), hal::Status::kOk);
    rig.pump(6);
    ASSERT_GE(rig.out.set_points.size(), 2u);
    const protocol::SetPoint accepted = rig.out.set_points[rig.out.set_points.size() - 2];
    const protocol::SetPoint refused = rig.out.set_points.back();
    rig.out.pending.clear();  // the servo never moves to it

    protocol::Abort abort;
    abort.reason = protocol::AbortReason::kMoveRejected;
    abort.source = hal::BoardId::kServo;
    abort.component = protocol::Component::kAxisTilt;
    abort.move_id = refused.move_id + 1;  // not the move in flight: stale
    rig.service.on_abort(abort);
    EXPECT_TRUE(rig.out.results().empty());
    EXPECT_EQ(rig.service.status().stale_messages, 1u);

    abort.move_id = refused.move_id;
    rig.service.on_abort(abort);
    const auto results = rig.out.results();
    ASSERT_EQ(results.size(), 1u);
    EXPECT_EQ(results[0].outcome, protocol::AssemblyOutcome::kFailed);
    EXPECT_EQ(results[0].reason, protocol::AssemblyReason::kMoveRejected);
    const protocol::SetPoint retract = rig.out.set_points.back();
    EXPECT_FLOAT_EQ(retract.grip_x_in, accepted.grip_x_in);
    EXPECT_FLOAT_EQ(retract.grip_theta_rad, accepted.grip_theta_rad);
    EXPECT_EQ(rig.service.status().state, SeriesState::kWithdrawing);
    rig.pump();
    EXPECT_EQ(rig.out.results().size(), 2u);
}

// A fault while the peg is being withdrawn ends the series between two assemblies: there is
// no assembly to record it, so the status says why.
TEST(LearnerService, AFaultDuringTheWithdrawStopsTheSeriesAndSaysWhy) {
    Rig rig;
    ASSERT_EQ(rig.service.start(3), hal::Status::kOk);
    rig.pump(6);
    protocol::Abort abort = rig.abort_instead_of_settling(protocol::AbortReason::kMoveRejected);
    abort.source = hal::BoardId::kServo;
    rig.service.on_abort(abort);  // the assembly fails; the retract is on its way
    ASSERT_EQ(rig.service.status().state, SeriesState::kWithdrawing);
    EXPECT_EQ(rig.service.status().stopped_between, protocol::AssemblyReason::kNone);

    abort.reason = protocol::AbortReason::kSensorFault;
    abort.source = hal::BoardId::kForceIo;
    rig.service.on_abort(abort);
    const LearnerStatus s = rig.service.status();
    EXPECT_EQ(s.state, SeriesState::kIdle);
    EXPECT_EQ(s.stopped_between, protocol::AssemblyReason::kSensorFault);
    EXPECT_EQ(rig.out.results().size(), 1u);
}

TEST(LearnerService, FaultAbortsEndTheSeriesAndFlagTheHeartbeat) {
    const std::pair<protocol::AbortReason, protocol::AssemblyReason> cases[] = {
        {protocol::AbortReason::kSensorFault, protocol::AssemblyReason::kSensorFault},
        {protocol::AbortReason::kServoFault, protocol::AssemblyReason::kServoFault},
        {protocol::AbortReason::kHeartbeatLost, protocol::AssemblyReason::kLinkLost},
        {protocol::AbortReason::kOperator, protocol::AssemblyReason::kOperator},
    };
    for (const auto& [abort_reason, expected] : cases) {
        Rig rig;
        ASSERT_EQ(rig.service.start(5), hal::Status::kOk);
        rig.pump(4);
        rig.out.pending.clear();
        protocol::Abort abort;
        abort.reason = abort_reason;
        rig.service.on_abort(abort);
        EXPECT_FALSE(rig.service.running());
        const auto results = rig.out.results();
        ASSERT_EQ(results.size(), 1u);
        EXPECT_EQ(results[0].reason, expected);
        EXPECT_EQ(rig.out.records.back().outcome, protocol::AssemblyOutcome::kAborted);
        EXPECT_FLOAT_EQ(rig.out.set_points.back().grip_z_in, 1.0F);  // withdrawn
        rig.service.tick(0);
        EXPECT_EQ(rig.out.heartbeats.back().flags, protocol::kHeartbeatFaulted);
    }
}

TEST(LearnerService, AbortWhileIdleIsCountedAndChangesNothing) {
    Rig rig;
    rig.service.on_abort(protocol::Abort{});
    EXPECT_EQ(rig.service.status().ignored_aborts, 1u);
    EXPECT_TRUE(rig.out.records.empty());
    EXPECT_TRUE(rig.out.set_points.empty());
}

TEST(LearnerService, StopMidSeriesWithdrawsRecordsAndGoesIdle) {
    Rig rig;
    ASSERT_EQ(rig.service.start(10), hal::Status::kOk);
    rig.pump(40);
    ASSERT_TRUE(rig.service.running());
    const std::size_t done = rig.out.results().size();
    const std::uint32_t assembly = rig.service.status().assembly;
    const bool moving = rig.service.status().state == SeriesState::kMoving;
    const std::size_t sent = rig.out.set_points.size();

    EXPECT_TRUE(rig.service.stop());
    EXPECT_FALSE(rig.service.running());
    const auto results = rig.out.results();
    ASSERT_EQ(results.size(), done + 1);
    EXPECT_EQ(results.back().number, assembly);
    EXPECT_EQ(results.back().outcome, protocol::AssemblyOutcome::kAborted);
    EXPECT_EQ(results.back().reason, protocol::AssemblyReason::kOperator);
    EXPECT_EQ(rig.out.set_points.size(), sent + (moving ? 1 : 0));

    // Whatever force_io still answers is stale; nothing restarts.
    const std::size_t records = rig.out.records.size();
    rig.pump();
    EXPECT_EQ(rig.out.records.size(), records);
    EXPECT_FALSE(rig.service.stop());
    EXPECT_EQ(rig.service.start(2), hal::Status::kOk);  // a new series may begin
}

TEST(LearnerService, StartRefusesBadCountsAndASecondSeries) {
    Rig rig;
    EXPECT_EQ(rig.service.start(0), hal::Status::kInvalidArgument);
    EXPECT_EQ(rig.service.start(kMaxSeriesLength + 1), hal::Status::kInvalidArgument);
    EXPECT_TRUE(rig.out.records.empty());
    EXPECT_EQ(rig.service.start(kMaxSeriesLength), hal::Status::kOk);
    EXPECT_EQ(rig.service.start(1), hal::Status::kNotReady);
    EXPECT_EQ(rig.service.status().series_length, kMaxSeriesLength);
}

TEST(LearnerService, FailedOffsetResetFailsTheAssemblyWithoutMoving) {
    Rig rig;
    ASSERT_EQ(rig.service.start(2), hal::Status::kOk);
    rig.out.pending.clear();
    rig.service.on_offsets_reset(protocol::OffsetResult::kFailed);
    const auto results = rig.out.results();
    ASSERT_EQ(results.size(), 1u);
    EXPECT_EQ(results[0].outcome, protocol::AssemblyOutcome::kFailed);
    EXPECT_EQ(results[0].reason, protocol::AssemblyReason::kOffsetResetFailed);
    EXPECT_TRUE(rig.out.set_points.empty());
    EXPECT_EQ(rig.out.offset_requests.size(), 2u);  // the next assembly asks again
}

TEST(LearnerService, ARejectedSetPointStopsTheSeries) {
    Rig rig;
    rig.out.set_point_status = hal::Status::kOverflow;
    ASSERT_EQ(rig.service.start(3), hal::Status::kOk);
    rig.pump();
    EXPECT_FALSE(rig.service.running());
    const auto results = rig.out.results();
    ASSERT_EQ(results.size(), 1u);
    EXPECT_EQ(results[0].reason, protocol::AssemblyReason::kLinkLost);
    EXPECT_GE(rig.service.status().send_failures, 1u);
}

TEST(LearnerService, TheServosReportedGripIsTheMeasurement) {
    Rig rig;
    ASSERT_EQ(rig.service.start(1), hal::Status::kOk);
    rig.pump(1);  // offsets: the start move is out
    const protocol::SetPoint start = rig.out.set_points.back();
    const protocol::ServoStatus report =
        fixture::servo_report(start.move_id, 0.03F, start.grip_z_in, 0.002F);
    rig.service.on_servo_status(report);
    protocol::ServoStatus other = report;  // a report for another move changes nothing
    other.move_id = start.move_id + 1;
    other.position[0] = 0.5F;
    rig.service.on_servo_status(other);
    rig.pump(1);
    // The driver starts from where the servo says the peg is, and steps down the NAP.
    const protocol::SetPoint next = rig.out.set_points.back();
    EXPECT_FLOAT_EQ(next.grip_x_in, 0.03F);
    EXPECT_FLOAT_EQ(next.grip_theta_rad, 0.002F);
    EXPECT_LT(next.grip_z_in, start.grip_z_in);
}

TEST(LearnerService, HeartbeatsComeEveryPeriodAndSayWhetherASeriesRuns) {
    Rig rig;
    ServiceSettings settings;
    settings.heartbeat_period = 100000;
    rig.service.set_settings(settings);
    for (const hal::Microseconds now : {0u, 50000u, 99999u, 100000u, 150000u, 260000u}) {
        rig.service.tick(now);
    }
    ASSERT_EQ(rig.out.heartbeats.size(), 3u);  // at 0, 100 ms and 260 ms
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(rig.out.heartbeats[i].board, hal::BoardId::kLearner);
        EXPECT_EQ(rig.out.heartbeats[i].counter, i + 1);
        EXPECT_EQ(rig.out.heartbeats[i].flags, 0u);
    }
    ASSERT_EQ(rig.service.start(1), hal::Status::kOk);
    rig.service.tick(360000);
    EXPECT_EQ(rig.out.heartbeats.back().flags, protocol::kHeartbeatRunning);
    EXPECT_EQ(rig.service.status().heartbeats, 4u);
}

TEST(LearnerService, AssemblyDurationComesFromTheTicks) {
    Rig rig;
    rig.service.tick(1000);
    ASSERT_EQ(rig.service.start(1), hal::Status::kOk);
    rig.pump(5);
    rig.service.tick(2501000);
    rig.pump();
    const auto results = rig.out.results();
    ASSERT_EQ(results.size(), 1u);
    EXPECT_EQ(results[0].sim_duration_us, 2500000u);
}

TEST(LearnerService, RestoreLoadsTheStoredTableAndSameSeedSameSeries) {
    Rig first;
    ASSERT_EQ(first.service.start(12), hal::Status::kOk);
    first.pump();

    // A reboot: a fresh service over the same memory board finds the table.
    Rig second;
    second.memory = first.memory;
    second.window = {second.memory.data(), second.memory.size()};
    second.words = SharedWindowStore(second.window);
    ASSERT_EQ(second.service.restore(), hal::Status::kOk);
    EXPECT_EQ(second.table_text(), first.table_text());

    Rig again;
    ASSERT_EQ(again.service.start(12), hal::Status::kOk);
    again.pump();
    EXPECT_EQ(again.table_text(), first.table_text());
    ASSERT_EQ(again.out.records.size(), first.out.records.size());
    for (std::size_t i = 0; i < again.out.records.size(); ++i) {
        EXPECT_EQ(again.out.records[i], first.out.records[i]);
    }
}

namespace end_work {

// Answers the oldest request the service made, without giving it a background pass.
void answer_one(Rig& rig) {
    ASSERT_FALSE(rig.out.pending.empty());
    const fixture::Pending p = rig.out.pending.front();
    rig.out.pending.pop_front();
    if (p.kind == fixture::Pending::kOffsetReset) {
        rig.service.on_offsets_reset(protocol::OffsetResult::kOk);
    } else {
        rig.service.on_settled(fixture::toy_settled(p.set_point, rig.goal));
    }
}

// Runs assemblies (with background passes) until one ends inserted with at least
// `points` branch points; returns when its result record is out, before any work() after.
void run_to_an_insertion(Rig& rig, std::uint32_t points) {
    for (;;) {
        const std::size_t results = rig.out.results().size();
        answer_one(rig);
        if (rig.out.results().size() > results) {
            const protocol::AssemblyRecord last = rig.out.results().back();
            if (last.outcome == protocol::AssemblyOutcome::kInserted &&
                last.branch_points >= points) {
                return;
            }
        }
        while (rig.out.pending.empty() && rig.service.work()) {
        }
        ASSERT_FALSE(rig.out.pending.empty()) << "the series ended first";
    }
}

}  // namespace end_work

// The inserted assembly's records and table save go out a piece a background pass, in
// order; the withdraw settling first does not begin the next assembly before they are out.
TEST(LearnerService, AnAssemblysEndWorkGoesOutInBoundedPiecesBeforeTheNextBegins) {
    Rig rig;
    ASSERT_EQ(rig.service.start(30), hal::Status::kOk);
    end_work::run_to_an_insertion(rig, 2);
    const protocol::AssemblyRecord result = rig.out.results().back();
    const std::size_t points_before = rig.out.branch_points.size();
    const std::size_t records_before = rig.out.records.size();
    const std::uint32_t generation = rig.service.status().table_generation;
    EXPECT_TRUE(rig.service.finishing_work());
    EXPECT_TRUE(rig.store.saving());
    EXPECT_EQ(rig.out.branch_points.size(), points_before);  // none yet: all go in pieces

    // The withdraw settles at once: the learner waits.
    ASSERT_EQ(rig.out.pending.size(), 1u);
    end_work::answer_one(rig);
    EXPECT_EQ(rig.service.status().state, SeriesState::kFinishing);
    EXPECT_TRUE(rig.service.running());
    EXPECT_EQ(rig.out.records.size(), records_before);
    EXPECT_TRUE(rig.out.pending.empty());

    std::size_t passes = 0;
    while (rig.service.finishing_work()) {
        const std::size_t sent = rig.out.branch_points.size();
        ASSERT_TRUE(rig.service.work());
        ++passes;
        EXPECT_LE(rig.out.branch_points.size() - sent, kBranchPointsPerWork);
        if (rig.service.finishing_work()) {
            EXPECT_EQ(rig.service.status().state, SeriesState::kFinishing);
            EXPECT_EQ(rig.out.records.size(), records_before);
            EXPECT_EQ(rig.service.status().table_generation, generation);
        }
    }
    EXPECT_GT(passes, 1u);
    EXPECT_EQ(rig.service.status().table_generation, generation + 1);
    ASSERT_EQ(rig.out.branch_points.size(), points_before + result.branch_points);
    for (std::uint32_t i = 0; i < result.branch_points; ++i) {
        EXPECT_EQ(rig.out.branch_points[points_before + i].assembly, result.number);
        EXPECT_EQ(rig.out.branch_points[points_before + i].index, i);
    }
    // The next assembly began in the pass that finished the work.
    EXPECT_EQ(rig.service.status().state, SeriesState::kResetting);
    ASSERT_EQ(rig.out.records.size(), records_before + 1);
    EXPECT_EQ(rig.out.records.back().outcome, protocol::AssemblyOutcome::kStarted);
    EXPECT_EQ(rig.out.records.back().number, result.number + 1);
    EXPECT_FALSE(rig.service.work());

    // What is on the memory board is the table, exactly.
    TestTable loaded;
    ASSERT_EQ(rig.store.load(loaded), hal::Status::kOk);
    std::string text(64 * 1024, '\0');
    text.resize(lrn::dump_table_text(loaded, text.data(), text.size()).bytes);
    EXPECT_EQ(text, rig.table_text());
}

// stop() during the withdraw after an insertion leaves the learner idle with the save and
// records not yet out; a start() then waits for them, and its first record follows them.
TEST(LearnerService, AStartBeforeTheLastWorkIsOutWaitsForIt) {
    Rig rig;
    ASSERT_EQ(rig.service.start(30), hal::Status::kOk);
    end_work::run_to_an_insertion(rig, 1);
    const protocol::AssemblyRecord result = rig.out.results().back();
    const std::size_t points_before = rig.out.branch_points.size();
    const std::uint32_t generation = rig.service.status().table_generation;
    ASSERT_EQ(rig.service.status().state, SeriesState::kWithdrawing);
    EXPECT_TRUE(rig.service.stop());
    EXPECT_FALSE(rig.service.running());
    rig.out.pending.clear();
    ASSERT_TRUE(rig.service.finishing_work());
    EXPECT_EQ(rig.service.replace_table(TestTable{}), hal::Status::kNotReady);

    ASSERT_EQ(rig.service.start(2), hal::Status::kOk);
    EXPECT_EQ(rig.service.status().state, SeriesState::kFinishing);
    EXPECT_TRUE(rig.out.pending.empty());  // no offset reset asked for yet
    EXPECT_EQ(rig.service.start(2), hal::Status::kNotReady);
    const std::size_t records_before = rig.out.records.size();
    while (rig.service.finishing_work()) {
        EXPECT_EQ(rig.out.records.size(), records_before);
        ASSERT_TRUE(rig.service.work());
    }
    EXPECT_EQ(rig.out.branch_points.size(), points_before + result.branch_points);
    EXPECT_EQ(rig.service.status().table_generation, generation + 1);
    ASSERT_EQ(rig.out.records.size(), records_before + 1);
    EXPECT_EQ(rig.out.records.back().outcome, protocol::AssemblyOutcome::kStarted);
    EXPECT_EQ(rig.out.records.back().number, 1u);
    EXPECT_EQ(rig.service.status().state, SeriesState::kResetting);
}

// stop() while the learner waits for the last assembly's work ends the series there; the
// work still finishes, and nothing begins after it.
TEST(LearnerService, StopWhileFinishingEndsTheSeriesAndTheWorkStillFinishes) {
    Rig rig;
    ASSERT_EQ(rig.service.start(30), hal::Status::kOk);
    end_work::run_to_an_insertion(rig, 2);
    const protocol::AssemblyRecord result = rig.out.results().back();
    const std::size_t points_before = rig.out.branch_points.size();
    const std::uint32_t generation = rig.service.status().table_generation;
    end_work::answer_one(rig);  // the withdraw
    ASSERT_EQ(rig.service.status().state, SeriesState::kFinishing);

    EXPECT_TRUE(rig.service.stop());
    EXPECT_FALSE(rig.service.running());
    const std::size_t records = rig.out.records.size();
    while (rig.service.work()) {
    }
    EXPECT_EQ(rig.out.branch_points.size(), points_before + result.branch_points);
    EXPECT_EQ(rig.service.status().table_generation, generation + 1);
    EXPECT_EQ(rig.out.records.size(), records);
    EXPECT_FALSE(rig.service.running());
    EXPECT_TRUE(rig.out.pending.empty());
}

}  // namespace
}  // namespace mitpar::firmware::learner

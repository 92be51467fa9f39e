#include "firmware/protocol/messages.hpp"

#include <gtest/gtest.h>

#include <bit>

namespace mitpar::protocol {

using hal::BoardId;
using hal::Status;
using hal::messaging::Message;

namespace {

template <typename T>
T round_trip(const T& in) {
    Message wire;
    encode(in, wire);
    EXPECT_EQ(wire.type, static_cast<std::uint16_t>(T::kType));
    EXPECT_EQ(wire.length, T::kWords);
    // A sender's exact-size encoding writes the same words.
    Words<T> words;
    encode(in, words);
    EXPECT_EQ(words.kType, wire.type);
    EXPECT_EQ(words.kLength, wire.length);
    for (std::size_t i = 0; i < T::kWords; ++i) {
        EXPECT_EQ(words.payload[i], wire.payload[i]) << "word " << i;
    }
    T out{};
    EXPECT_EQ(decode(wire, out), Status::kOk);
    return out;
}

Wrench sample_wrench(float base) {
    return Wrench{base, base + 1.5f, -base, base * 0.25f, -2.0f, 1e-3f};
}

TEST(Messages, EveryMessageRoundTrips) {
    SetPoint set_point;
    set_point.move_id = 17;
    set_point.frame = SetPointFrame::kAxes;
    set_point.grip_x_in = 0.01f;
    set_point.grip_z_in = -0.1f;
    set_point.grip_theta_rad = 0.002f;
    set_point.axis[5] = 3.25f;
    EXPECT_EQ(round_trip(set_point), set_point);

    ServoStatus status;
    status.tick = 123456;
    status.move_id = 17;
    status.position[2] = -1.25f;
    status.following_error[0] = 1e-4f;
    status.amplifiers_enabled = 0x3F;
    status.faults = kFaultFollowingError | kFaultLimit;
    EXPECT_EQ(round_trip(status), status);

    const ForceSample sample{99, sample_wrench(0.5f)};
    EXPECT_EQ(round_trip(sample), sample);

    const Settled settled{
        18, sample_wrench(3.0f), sample_wrench(-40.0f), -0.75f, 24, 0.02f, -0.5f, -0.003f};
    EXPECT_EQ(round_trip(settled), settled);

    const MoveDone move_done{18, -0.25f, 0.01f, -0.249f, 0.002f, 4321, kMoveInPosition};
    EXPECT_EQ(round_trip(move_done), move_done);

    const ForceCommand command{ForceOp::kOffsetReset, 7};
    EXPECT_EQ(round_trip(command), command);

    const OffsetResetDone failed{7, OffsetResult::kFailed};
    EXPECT_EQ(round_trip(failed), failed);
    const OffsetResetDone done{8, OffsetResult::kOk};
    EXPECT_EQ(round_trip(done), done);

    const Abort abort{
        AbortReason::kForceOverload, BoardId::kForceIo, Component::kFz, 51.0f, 50.0f, 18};
    EXPECT_EQ(round_trip(abort), abort);

    const Heartbeat heartbeat{BoardId::kLearner, 4000000000u, kHeartbeatRunning};
    EXPECT_EQ(round_trip(heartbeat), heartbeat);

    const AssemblyRecord record{
        42, AssemblyOutcome::kFailed, AssemblyReason::kMoveLimit, 7, 31, 4, 25,
        2,  0x123456789ABCull};
    EXPECT_EQ(round_trip(record), record);

    TableChunk chunk;
    chunk.op = TableOp::kStore;
    chunk.generation = 3;
    chunk.offset = 640;
    chunk.bytes = 61;
    for (std::size_t i = 0; i < kTableChunkBytes; ++i) {
        chunk.data[i] = static_cast<std::uint8_t>(i < chunk.bytes ? i * 7 + 1 : 0);
    }
    chunk.crc = chunk_data_crc(chunk);
    EXPECT_EQ(round_trip(chunk), chunk);
}

TEST(Messages, BranchPointRecordRoundTripsWithSignedFields) {
    BranchPointRecord point;
    point.assembly = 12;
    point.index = 3;
    point.key_count = 5;
    const std::int32_t key[] = {0, 5, -1, 2, 32767};
    for (std::size_t i = 0; i < 5; ++i) {
        point.key[i] = key[i];
    }
    point.net_x = -7;
    point.net_theta = 2;
    point.distance = -12;
    point.first_x_direction = -1;
    point.theta_direction_first_x = 1;
    point.theta_direction_second_x = -1;
    point.flags = kBranchKnown | kBranchBold;
    EXPECT_EQ(round_trip(point), point);

    Message wire;
    encode(point, wire);
    EXPECT_EQ(wire.payload[3 + 2], 0xFFFFFFFFu);  // key[2] == -1, two's complement
    wire.payload[2] = kBranchKeySlots + 1;        // more indices than a key holds
    BranchPointRecord out;
    EXPECT_EQ(decode(wire, out), Status::kCorrupt);

    AssemblyRecord started;
    started.number = 5;
    started.outcome = AssemblyOutcome::kStarted;
    started.reason = AssemblyReason::kOffsetResetFailed;
    EXPECT_EQ(round_trip(started), started);
}

TEST(Messages, ProbeRecordRoundTripsAndRefusesUnknownOutcomes) {
    ProbeRecord probe;
    probe.number = 4;
    probe.step = 117;
    probe.outcome = ProbeOutcome::kReachedLimit;
    probe.x_in = 0.001f;
    probe.z_in = -2.925f;
    probe.theta_rad = -1e-4f;
    probe.fx = -0.63f;
    probe.fz = -0.004f;
    probe.ftheta = 2.18f;
    probe.dfx_dz = 7.17f;
    probe.dfz_dz = 0.09f;
    probe.dftheta_dz = -24.5f;
    EXPECT_EQ(round_trip(probe), probe);
    ProbeRecord aborted;
    aborted.outcome = ProbeOutcome::kAborted;
    aborted.reason = AssemblyReason::kForceOverload;
    EXPECT_EQ(round_trip(aborted), aborted);

    Message wire;
    encode(probe, wire);
    EXPECT_EQ(wire.payload[1], 117u);
    EXPECT_EQ(wire.payload[5], std::bit_cast<std::uint32_t>(-2.925f));  // Z after the pose's X
    ProbeRecord out;
    for (const std::uint32_t outcome : {0u, 6u}) {
        Message bad = wire;
        bad.payload[2] = outcome;
        EXPECT_EQ(decode(bad, out), Status::kCorrupt) << outcome;
    }
    Message bad_reason = wire;
    bad_reason.payload[3] = static_cast<std::uint32_t>(AssemblyReason::kNoAnswer) + 1;
    EXPECT_EQ(decode(bad_reason, out), Status::kCorrupt);
    // An assembly record is not a probe record, whatever its length.
    AssemblyRecord record;
    encode(record, wire);
    EXPECT_EQ(decode(wire, out), Status::kCorrupt);
}

TEST(Messages, WireLayoutIsFixedWordByWord) {
    // The layout is the contract between boards and host: field order, float bits,
    // 64-bit values high word first, bytes first-in-the-top.
    SetPoint set_point;
    set_point.move_id = 0x01020304u;
    set_point.frame = SetPointFrame::kGrip;
    set_point.grip_x_in = 1.5f;
    Message wire;
    encode(set_point, wire);
    EXPECT_EQ(wire.payload[0], 0x01020304u);
    EXPECT_EQ(wire.payload[1], 0u);
    EXPECT_EQ(wire.payload[2], 0x3FC00000u);  // IEEE-754 single 1.5

    AssemblyRecord record;
    record.sim_duration_us = 0x0000000500000007ull;
    encode(record, wire);
    EXPECT_EQ(wire.payload[8], 5u);
    EXPECT_EQ(wire.payload[9], 7u);

    TableChunk chunk;
    chunk.data[0] = 0xAB;
    chunk.data[3] = 0xCD;
    encode(chunk, wire);
    EXPECT_EQ(wire.payload[5], 0xAB0000CDu);
}

TEST(Messages, DecodeRefusesWrongTypeLengthOrEnums) {
    Message wire;
    encode(Heartbeat{BoardId::kServo, 1, 0}, wire);
    SetPoint wrong;
    EXPECT_EQ(decode(wire, wrong), Status::kCorrupt);

    Heartbeat heartbeat;
    Message shortened = wire;
    shortened.length = Heartbeat::kWords - 1;
    EXPECT_EQ(decode(shortened, heartbeat), Status::kCorrupt);

    Message bad_board = wire;
    bad_board.payload[0] = hal::kBoardCount;
    EXPECT_EQ(decode(bad_board, heartbeat), Status::kCorrupt);

    Abort abort;
    encode(Abort{}, wire);
    wire.payload[0] = 0;  // no such reason
    EXPECT_EQ(decode(wire, abort), Status::kCorrupt);

    ForceCommand command;
    encode(ForceCommand{}, wire);
    wire.payload[0] = 2;  // no such operation
    EXPECT_EQ(decode(wire, command), Status::kCorrupt);

    OffsetResetDone done;
    encode(OffsetResetDone{}, wire);
    wire.payload[1] = 2;  // neither failed nor ok
    EXPECT_EQ(decode(wire, done), Status::kCorrupt);
}

TEST(Messages, TableChunkCarriesItsOwnCheck) {
    TableChunk chunk;
    chunk.op = TableOp::kLoadData;
    chunk.bytes = 4;
    chunk.data[0] = 1;
    chunk.crc = chunk_data_crc(chunk);
    Message wire;
    encode(chunk, wire);
    TableChunk out;
    ASSERT_EQ(decode(wire, out), Status::kOk);
    wire.payload[5] ^= 0x00010000u;  // a data byte changed after sealing
    EXPECT_EQ(decode(wire, out), Status::kCorrupt);

    chunk.bytes = kTableChunkBytes + 1;
    encode(chunk, wire);
    EXPECT_EQ(decode(wire, out), Status::kCorrupt);

    chunk.op = TableOp::kCommit;  // bytes is the table size here, crc covers the table
    chunk.bytes = 100000;
    chunk.crc = 0x12345678u;
    encode(chunk, wire);
    EXPECT_EQ(decode(wire, out), Status::kOk);
}

}  // namespace
}  // namespace mitpar::protocol

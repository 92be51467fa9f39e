// The message catalogue: plain fixed-size structs, one type id each, and their explicit
// serialisation into envelope payload words, so that boards and host agree bit for bit:
// one field per word in declaration order; float as its IEEE-754 bits; 64-bit values
// high word first; bytes packed four to a word, first byte in bits 31..24.
// Units: inches, radians, pounds, inch-pounds, microseconds of simulated/board time.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/axis.hpp"
#include "hal/board_id.hpp"
#include "hal/messaging/envelope.hpp"
#include "hal/status.hpp"

namespace mitpar::protocol {

enum class MessageType : std::uint16_t {
    kSetPoint = 0x0101,           // learner -> servo (ring)
    kServoStatus = 0x0102,        // servo -> learner (topic)
    kMoveDone = 0x0103,           // servo -> force_io and learner (rings)
    kForceSample = 0x0201,        // force_io -> learner (ring)
    kSettled = 0x0202,            // force_io -> learner (ring)
    kAbort = 0x0203,              // force_io -> servo and learner (ring)
    kForceCommand = 0x0204,       // learner -> force_io (ring)
    kOffsetResetDone = 0x0205,    // force_io -> learner (ring)
    kHeartbeat = 0x0301,          // every board (topic)
    kAssemblyRecord = 0x0401,     // learner -> memory board, for the host (ring)
    kTableChunk = 0x0402,         // learner <-> memory board (rings, one per direction)
    kBranchPointRecord = 0x0403,  // learner -> memory board, for the host (ring)
    kProbeRecord = 0x0404,        // learner -> memory board, for the host (ring)
};

struct Wrench {
    float fx = 0, fy = 0, fz = 0;  // lb
    float mx = 0, my = 0, mz = 0;  // in·lb
    bool operator==(const Wrench&) const = default;
};

enum class SetPointFrame : std::uint32_t { kGrip = 0, kAxes = 1 };

struct SetPoint {
    static constexpr MessageType kType = MessageType::kSetPoint;
    static constexpr std::uint16_t kWords = 5 + hal::kAxisCount;
    std::uint32_t move_id = 0;
    SetPointFrame frame = SetPointFrame::kGrip;
    // kGrip: the peg's grip point in the plane of the assembly.
    float grip_x_in = 0, grip_z_in = 0, grip_theta_rad = 0;
    // kAxes: X, Y, Z (in), Spin, Pan, Tilt (rad), indexed by Axis.
    float axis[hal::kAxisCount] = {};
    bool operator==(const SetPoint&) const = default;
};

// ServoStatus::faults bits.
inline constexpr std::uint32_t kFaultLimit = 1u << 0;
inline constexpr std::uint32_t kFaultFollowingError = 1u << 1;
inline constexpr std::uint32_t kFaultAmplifier = 1u << 2;
inline constexpr std::uint32_t kFaultWatchdog = 1u << 3;
inline constexpr std::uint32_t kFaultSetPointRejected = 1u << 4;
inline constexpr std::uint32_t kFaultEncoder = 1u << 5;   // an axis's encoder froze
inline constexpr std::uint32_t kFaultOverload = 1u << 6;  // force_io's overload Abort

struct ServoStatus {
    static constexpr MessageType kType = MessageType::kServoStatus;
    static constexpr std::uint16_t kWords = 5 + 2 * hal::kAxisCount;
    std::uint32_t tick = 0;
    std::uint32_t move_id = 0;  // last set point accepted
    float position[hal::kAxisCount] = {};
    float following_error[hal::kAxisCount] = {};
    std::uint32_t amplifiers_enabled = 0;  // bit i: Axis i
    std::uint32_t faults = 0;
    // Trips cleared by `reset` since start: a reader that missed the tripped statuses in
    // between (a latest-value topic keeps only the newest) still sees that a reset came.
    std::uint32_t trip_resets = 0;
    bool operator==(const ServoStatus&) const = default;
};

struct ForceSample {
    static constexpr MessageType kType = MessageType::kForceSample;
    static constexpr std::uint16_t kWords = 7;
    std::uint32_t sample = 0;  // frame counter
    Wrench wrench{};
    bool operator==(const ForceSample&) const = default;
};

struct Settled {
    static constexpr MessageType kType = MessageType::kSettled;
    static constexpr std::uint16_t kWords = 18;
    std::uint32_t move_id = 0;
    Wrench mean{};   // averaged over the settled window
    Wrench d_dz{};   // change of each component per inch of Z over the move (ΔF/ΔZ)
    float z_in = 0;  // Z at which the forces settled
    std::uint32_t samples = 0;
    // The grip pose the servo measured when the move reached its set point (MoveDone).
    float grip_x_in = 0, grip_z_in = 0, grip_theta_rad = 0;
    bool operator==(const Settled&) const = default;
};

// A move reached its set point: in position and nearly at rest for a few servo ticks
// (kMoveInPosition), or at rest short of it for longer (friction, contact: the bit clear),
// or still moving long after its set point arrived (kMoveTimedOut: a hunting axis; the
// servo stops waiting rather than hold the cell up).
// commanded_z_in is the set point's grip Z (force_io forms the move's dZ from it);
// the grip values are what the encoders measured at that moment.
inline constexpr std::uint32_t kMoveInPosition = 1u << 0;
inline constexpr std::uint32_t kMoveTimedOut = 1u << 1;

struct MoveDone {
    static constexpr MessageType kType = MessageType::kMoveDone;
    static constexpr std::uint16_t kWords = 7;
    std::uint32_t move_id = 0;
    float commanded_z_in = 0;
    float grip_x_in = 0, grip_z_in = 0, grip_theta_rad = 0;
    std::uint32_t tick = 0;  // the servo tick that saw it arrive
    std::uint32_t flags = 0;
    bool operator==(const MoveDone&) const = default;
};

enum class ForceOp : std::uint32_t {
    kOffsetReset = 1,  // zero the sensor now (no contact); answered by OffsetResetDone
};

struct ForceCommand {
    static constexpr MessageType kType = MessageType::kForceCommand;
    static constexpr std::uint16_t kWords = 2;
    ForceOp op = ForceOp::kOffsetReset;
    std::uint32_t assembly = 0;
    bool operator==(const ForceCommand&) const = default;
};

enum class OffsetResult : std::uint32_t { kFailed = 0, kOk = 1 };

struct OffsetResetDone {
    static constexpr MessageType kType = MessageType::kOffsetResetDone;
    static constexpr std::uint16_t kWords = 2;
    std::uint32_t assembly = 0;                   // of the request answered
    OffsetResult result = OffsetResult::kFailed;  // kFailed: contact, noise or timeout
    bool operator==(const OffsetResetDone&) const = default;
};

enum class AbortReason : std::uint32_t {
    kForceOverload = 1,
    kSensorFault = 2,
    kServoFault = 3,
    kHeartbeatLost = 4,
    kOperator = 5,
    kMoveRejected = 6,  // the servo refused a set point (outside travel, or not running)
};
enum class Component : std::uint32_t {
    kNone = 0,
    kFx,
    kFy,
    kFz,
    kMx,
    kMy,
    kMz,
    kAxisX,
    kAxisY,
    kAxisZ,
    kAxisSpin,
    kAxisPan,
    kAxisTilt,
    kLink,  // a channel or heartbeat between boards
};
// The servo names axis i (hal/axis.hpp) as kAxisX + i.
static_assert(static_cast<std::uint32_t>(Component::kAxisTilt) -
                      static_cast<std::uint32_t>(Component::kAxisX) + 1 ==
                  hal::kAxisCount,
              "one Component per axis");

struct Abort {
    static constexpr MessageType kType = MessageType::kAbort;
    static constexpr std::uint16_t kWords = 6;
    AbortReason reason = AbortReason::kForceOverload;
    hal::BoardId source = hal::BoardId::kForceIo;
    Component component = Component::kNone;
    float value = 0;  // what was measured
    float limit = 0;  // what it was compared against
    std::uint32_t move_id = 0;
    bool operator==(const Abort&) const = default;
};

// Heartbeat::flags bits.
inline constexpr std::uint32_t kHeartbeatRunning = 1u << 0;
inline constexpr std::uint32_t kHeartbeatFaulted = 1u << 1;

struct Heartbeat {
    static constexpr MessageType kType = MessageType::kHeartbeat;
    static constexpr std::uint16_t kWords = 3;
    hal::BoardId board = hal::BoardId::kServo;
    std::uint32_t counter = 0;
    std::uint32_t flags = 0;
    bool operator==(const Heartbeat&) const = default;
};

// kStarted announces an assembly before its first move (its counts are zero): the host
// simulation presents a new peg and hole with new initial errors when it sees it.
enum class AssemblyOutcome : std::uint32_t {
    kInserted = 1,
    kFailed = 2,
    kAborted = 3,
    kStarted = 4,
};
enum class AssemblyReason : std::uint32_t {
    kNone = 0,
    kMoveLimit = 1,  // gave up after the allowed number of moves
    kForceOverload = 2,
    kNoMoveLeft = 3,  // backtracking exhausted every saved move
    kOperator = 4,
    kLinkLost = 5,
    kSensorFault = 6,         // JR3 disconnected or saturated
    kServoFault = 7,          // the servo tripped
    kInvalidMeasurement = 8,  // a non-finite settled measurement
    kInvalidConfig = 9,       // the learner configuration failed validation
    kOffsetResetFailed = 10,  // force_io could not zero the sensor before the assembly
    kNoAnswer = 11,           // no Settled (servo or force_io) within the answer timeout
    kMoveRejected = 12,       // the servo refused a move (outside an axis's travel)
};

struct AssemblyRecord {
    static constexpr MessageType kType = MessageType::kAssemblyRecord;
    static constexpr std::uint16_t kWords = 10;
    std::uint32_t number = 0;
    AssemblyOutcome outcome = AssemblyOutcome::kInserted;
    AssemblyReason reason = AssemblyReason::kNone;
    std::uint32_t necessary_x_moves = 0;
    std::uint32_t total_x_moves = 0;
    std::uint32_t new_states = 0;
    std::uint32_t states_visited = 0;
    std::uint32_t branch_points = 0;
    std::uint64_t sim_duration_us = 0;
    bool operator==(const AssemblyRecord&) const = default;
};

// One branch point of an assembly (learner::BranchPoint), sent after the assembly's
// AssemblyRecord in chronological order, so the host can write branch_points.csv.
// distance is what backtracking stores for it (0 unless the assembly was inserted).
inline constexpr std::size_t kBranchKeySlots = 7;
inline constexpr std::uint32_t kBranchKnown = 1u << 0;  // the state was in the table
inline constexpr std::uint32_t kBranchBold = 1u << 1;   // a bold move was made there

struct BranchPointRecord {
    static constexpr MessageType kType = MessageType::kBranchPointRecord;
    static constexpr std::uint16_t kWords = 10 + kBranchKeySlots;
    std::uint32_t assembly = 0;
    std::uint32_t index = 0;  // 0-based, chronological
    std::uint32_t key_count = 0;
    std::int32_t key[kBranchKeySlots] = {};
    std::int32_t net_x = 0;
    std::int32_t net_theta = 0;
    std::int32_t distance = 0;
    std::int32_t first_x_direction = 0;
    std::int32_t theta_direction_first_x = 0;
    std::int32_t theta_direction_second_x = 0;
    std::uint32_t flags = 0;
    bool operator==(const BranchPointRecord&) const = default;
};

// The §4.1 state-resolution probe (the learner's `probe N`): per approach a kStarted
// announcement (the host presents the tilted hole then), a kStep after every NAP increment
// that settled under the force limit, and one result: kReachedLimit (eq. 2.1 met: the
// values are the §4.1 measurement), kGaveUp (probe_travel of NAP without meeting it) or
// kAborted (reason says why; the values are the last settled step's).
enum class ProbeOutcome : std::uint32_t {
    kStarted = 1,
    kStep = 2,
    kReachedLimit = 3,
    kGaveUp = 4,
    kAborted = 5,
};

struct ProbeRecord {
    static constexpr MessageType kType = MessageType::kProbeRecord;
    static constexpr std::uint16_t kWords = 13;
    std::uint32_t number = 0;  // approach of the running `probe N`, 1-based
    std::uint32_t step = 0;    // NAP increments made (0: the start pose)
    ProbeOutcome outcome = ProbeOutcome::kStarted;
    AssemblyReason reason = AssemblyReason::kNone;
    float x_in = 0, z_in = 0, theta_rad = 0;  // grip pose the servo reported
    float fx = 0, fz = 0, ftheta = 0;         // settled mean, lb and in·lb
    // Over the last increment, per inch of signed Z (dZ < 0 going in, as Figure 4.1); 0 at
    // the start pose.
    float dfx_dz = 0, dfz_dz = 0, dftheta_dz = 0;
    bool operator==(const ProbeRecord&) const = default;
};

enum class TableOp : std::uint32_t {
    kStore = 1,        // learner -> memory board: bytes at offset
    kLoadRequest = 2,  // learner -> memory board: send me the chunk at offset
    kLoadData = 3,     // memory board -> learner: bytes at offset
    kCommit = 4,       // learner -> memory board: table of `bytes` bytes complete, crc whole
};
inline constexpr std::size_t kTableChunkBytes = 64;

struct TableChunk {
    static constexpr MessageType kType = MessageType::kTableChunk;
    static constexpr std::uint16_t kWords = 5 + kTableChunkBytes / 4;
    TableOp op = TableOp::kStore;
    std::uint32_t generation = 0;  // which save of the table this belongs to
    std::uint32_t offset = 0;      // byte offset in the table
    std::uint32_t bytes = 0;       // valid bytes in data (kStore, kLoadData) or table size
    std::uint32_t crc = 0;         // CRC-32 of data[0, bytes) or, for kCommit, of the table
    std::uint8_t data[kTableChunkBytes] = {};
    bool operator==(const TableChunk&) const = default;
};
// The crc a kStore / kLoadData chunk must carry.
std::uint32_t chunk_data_crc(const TableChunk& chunk);

// encode: fills type, length and payload (sequence is the channel's business).
// decode: kCorrupt if the type, length or any enum is wrong, or a chunk's data fails
// its own CRC; `out` is then unspecified.
void encode(const SetPoint& in, hal::messaging::Message& out);
void encode(const ServoStatus& in, hal::messaging::Message& out);
void encode(const ForceSample& in, hal::messaging::Message& out);
void encode(const Settled& in, hal::messaging::Message& out);
void encode(const Abort& in, hal::messaging::Message& out);
void encode(const Heartbeat& in, hal::messaging::Message& out);
void encode(const AssemblyRecord& in, hal::messaging::Message& out);
void encode(const TableChunk& in, hal::messaging::Message& out);
void encode(const BranchPointRecord& in, hal::messaging::Message& out);
void encode(const OffsetResetDone& in, hal::messaging::Message& out);
void encode(const ForceCommand& in, hal::messaging::Message& out);
void encode(const MoveDone& in, hal::messaging::Message& out);
void encode(const ProbeRecord& in, hal::messaging::Message& out);
// A message's payload in a buffer of exactly its size: what a sender hands a ring or a
// topic, without a whole Message's room to clear on every send (encode(in, Message&)
// writes the same words).
template <typename M>
struct Words {
    static constexpr std::uint16_t kType = static_cast<std::uint16_t>(M::kType);
    static constexpr std::uint16_t kLength = M::kWords;
    std::uint32_t payload[M::kWords];
};
// Defined for every message above.
template <typename M>
void encode(const M& in, Words<M>& out);

hal::Status decode(const hal::messaging::Message& in, SetPoint& out);
hal::Status decode(const hal::messaging::Message& in, ServoStatus& out);
hal::Status decode(const hal::messaging::Message& in, ForceSample& out);
hal::Status decode(const hal::messaging::Message& in, Settled& out);
hal::Status decode(const hal::messaging::Message& in, Abort& out);
hal::Status decode(const hal::messaging::Message& in, Heartbeat& out);
hal::Status decode(const hal::messaging::Message& in, AssemblyRecord& out);
hal::Status decode(const hal::messaging::Message& in, TableChunk& out);
hal::Status decode(const hal::messaging::Message& in, BranchPointRecord& out);
hal::Status decode(const hal::messaging::Message& in, OffsetResetDone& out);
hal::Status decode(const hal::messaging::Message& in, ForceCommand& out);
hal::Status decode(const hal::messaging::Message& in, MoveDone& out);
hal::Status decode(const hal::messaging::Message& in, ProbeRecord& out);

}  // namespace mitpar::protocol

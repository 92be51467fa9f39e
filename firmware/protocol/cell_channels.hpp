// The cell's message plan: which channels live in which shared window, who writes and
// who reads each, and their sizes. Each window's owner formats its block at boot from
// these tables (hal/messaging/shared_block.hpp); peers attach and look channels up by id.
// What travels on each channel is the catalogue's (messages.hpp).
// The memory board has no processor: the learner formats it, the host reads from it.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/messaging/envelope.hpp"
#include "hal/messaging/shared_block.hpp"

namespace mitpar::protocol {

// Channel ids, unique across the cell so a trace names a channel unambiguously.
enum ChannelId : std::uint16_t {
    // Servo's DPRAM.
    kSetPoints = 0x0101,         // ring  learner -> servo: SetPoint
    kServoAborts = 0x0102,       // ring  force_io -> servo: Abort (overload)
    kLearnerHeartbeat = 0x0103,  // topic learner -> servo: Heartbeat (the servo watchdog)
    // Force/IO's DPRAM.
    kForceCommands = 0x0201,  // ring  learner -> force_io: offset reset requests
    kMoveEvents = 0x0202,     // ring  servo -> force_io: a move reached its set point
    // Learner's DPRAM.
    kForceEvents = 0x0301,       // ring  force_io -> learner: Settled, offset reset done, Abort
    kServoEvents = 0x0302,       // ring  servo -> learner: move done, Abort (servo trips)
    kServoStatus = 0x0303,       // topic servo -> learner: ServoStatus
    kServoHeartbeat = 0x0304,    // topic servo -> learner: Heartbeat
    kForceIoHeartbeat = 0x0305,  // topic force_io -> learner: Heartbeat
    // The memory board.
    kAssemblyLog = 0x0401,  // ring  learner -> host: Assembly-, BranchPoint-, ProbeRecord
};

// The payload room of every channel of the plan, in words: every message of the catalogue
// fits (messages.cpp checks each), and no more than an envelope carries.
inline constexpr std::uint32_t kChannelPayloadWords = 24;
static_assert(kChannelPayloadWords <= hal::messaging::kEnvelopeMaxPayloadWords);

using hal::messaging::ChannelKind;
using hal::messaging::ChannelSpec;
using hal::messaging::Party;

// clang-format off
inline constexpr ChannelSpec kServoDpram[] = {
    {kSetPoints,        ChannelKind::kRing,  Party::kLearner, Party::kServo,   16, kChannelPayloadWords},
    {kServoAborts,      ChannelKind::kRing,  Party::kForceIo, Party::kServo,    8, kChannelPayloadWords},
    {kLearnerHeartbeat, ChannelKind::kTopic, Party::kLearner, Party::kServo,    0, kChannelPayloadWords},
};
inline constexpr ChannelSpec kForceIoDpram[] = {
    {kForceCommands,    ChannelKind::kRing,  Party::kLearner, Party::kForceIo,  8, kChannelPayloadWords},
    {kMoveEvents,       ChannelKind::kRing,  Party::kServo,   Party::kForceIo, 16, kChannelPayloadWords},
};
inline constexpr ChannelSpec kLearnerDpram[] = {
    {kForceEvents,      ChannelKind::kRing,  Party::kForceIo, Party::kLearner, 16, kChannelPayloadWords},
    {kServoEvents,      ChannelKind::kRing,  Party::kServo,   Party::kLearner, 16, kChannelPayloadWords},
    {kServoStatus,      ChannelKind::kTopic, Party::kServo,   Party::kLearner,  0, kChannelPayloadWords},
    {kServoHeartbeat,   ChannelKind::kTopic, Party::kServo,   Party::kLearner,  0, kChannelPayloadWords},
    {kForceIoHeartbeat, ChannelKind::kTopic, Party::kForceIo, Party::kLearner,  0, kChannelPayloadWords},
};
// 256 slots: the host may drain the log only every few simulated milliseconds, and one
// assembly writes its record plus up to 64 branch points.
inline constexpr ChannelSpec kMemoryBoard[] = {
    {kAssemblyLog,      ChannelKind::kRing,  Party::kLearner, Party::kHost,   256, kChannelPayloadWords},
};
// clang-format on

template <std::size_t N>
constexpr std::size_t count_of(const ChannelSpec (&)[N]) {
    return N;
}

}  // namespace mitpar::protocol

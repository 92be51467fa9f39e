// The shared block: the start of a window that holds message channels (a board's DPRAM,
// or the memory board). Its owner formats it at boot; peers attach and find their
// channels in the directory. Layout in words:
//
//   0  magic        kBlockMagic ('MPAR'), stored last by format
//   1  version      kLayoutVersion
//   2  byte order   kByteOrderMarker stored natively (a reader seeing it reversed has
//                   the wrong byte order, e.g. a little-endian host reading a board)
//   3  owner        BoardId of the owner, the board to ring after writing to it
//   4  block words  words in use from word 0
//   5  channels     entries in the directory (<= kMaxChannels)
//   6  crc          CRC-32 over words 1..5 and the directory
//   7… directory    per channel: id << 16 | kind << 8 | producer << 4 | consumer,
//                   offset (words from word 0), size (words)
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/board_id.hpp"
#include "hal/shared_window.hpp"
#include "hal/status.hpp"

namespace mitpar::hal::messaging {

inline constexpr std::uint32_t kBlockMagic = 0x4D504152u;  // "MPAR"
// The block's layout and its messages' (firmware/protocol/messages.hpp): 2 added
// ServoStatus::trip_resets and AbortReason::kMoveRejected.
inline constexpr std::uint32_t kLayoutVersion = 2;
inline constexpr std::uint32_t kByteOrderMarker = 0x01020304u;
inline constexpr std::size_t kMaxChannels = 16;
inline constexpr std::size_t kBlockHeaderWords = 7;
inline constexpr std::size_t kDirectoryEntryWords = 3;

enum class ChannelKind : std::uint8_t { kRing = 1, kTopic = 2 };

// Who writes or reads a channel: a processor board, or the host (through the memory
// board, which has no processor of its own).
enum class Party : std::uint8_t { kServo = 0, kForceIo = 1, kLearner = 2, kHost = 3 };
constexpr Party party_of(BoardId board) {
    return static_cast<Party>(index_of(board));
}

struct ChannelSpec {
    std::uint16_t id = 0;
    ChannelKind kind = ChannelKind::kRing;
    Party producer = Party::kServo;
    Party consumer = Party::kServo;
    std::uint32_t capacity = 0;  // slots (rings only; a power of two)
    std::uint32_t max_payload_words = 0;
};

struct ChannelEntry {
    std::uint16_t id = 0;
    ChannelKind kind = ChannelKind::kRing;
    Party producer = Party::kServo;
    Party consumer = Party::kServo;
    std::uint32_t offset = 0;
    std::uint32_t words = 0;
};

enum class BlockError {
    kNone,
    kWindowTooSmall,
    kBadMagic,  // not formatted (yet): the owner may still be booting
    kWrongByteOrder,
    kBadVersion,
    kBadDirectory,  // header or directory fails its CRC or bounds
    kBadSpec,       // format: an invalid channel description
    kNoSuchChannel,
};
const char* to_string(BlockError error);

struct BlockResult {
    Status status = Status::kOk;
    BlockError error = BlockError::kNone;
    bool ok() const { return status == Status::kOk; }
};

// Words a block with these channels needs.
std::size_t block_words(const ChannelSpec* specs, std::size_t count);

// Owner, at boot: writes the header and directory and formats every channel (rings
// empty, topics never written). The magic goes last, so a peer attaching meanwhile
// sees kBadMagic and tries again.
BlockResult format_block(SharedWindow window, BoardId owner, const ChannelSpec* specs,
                         std::size_t count);

class SharedBlock {
  public:
    // Peer: checks header and directory and keeps a local copy of the directory.
    BlockResult attach(SharedWindow window);
    // The window of channel `id`, checked to be of `kind`.
    BlockResult channel(std::uint16_t id, ChannelKind kind, SharedWindow& out) const;
    BoardId owner() const { return owner_; }
    std::size_t channel_count() const { return count_; }
    const ChannelEntry& entry(std::size_t index) const { return entries_[index]; }

  private:
    SharedWindow window_{};
    BoardId owner_ = BoardId::kServo;
    ChannelEntry entries_[kMaxChannels] = {};
    std::size_t count_ = 0;
};

}  // namespace mitpar::hal::messaging

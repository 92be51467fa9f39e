// The three processor boards of the cage, as every image names its peers.
#pragma once

#include <cstdint>

namespace mitpar::hal {

enum class BoardId : std::uint8_t { kServo = 0, kForceIo = 1, kLearner = 2 };
inline constexpr unsigned kBoardCount = 3;
// Every board, in BoardId order.
inline constexpr BoardId kBoards[kBoardCount] = {BoardId::kServo, BoardId::kForceIo,
                                                 BoardId::kLearner};

constexpr unsigned index_of(BoardId board) {
    return static_cast<unsigned>(board);
}
const char* to_string(BoardId board);

}  // namespace mitpar::hal

#include "hal/board_id.hpp"

namespace mitpar::hal {

const char* to_string(BoardId board) {
    switch (board) {
        case BoardId::kServo:
            return "servo";
        case BoardId::kForceIo:
            return "force_io";
        case BoardId::kLearner:
            return "learner";
    }
    return "unknown board";
}

}  // namespace mitpar::hal

#include "board/cage/processor_board.hpp"

#include "board/cage/cage_table.hpp"
#include "board/ironics_iv3201a/dpram_window.hpp"
#include "board/ironics_iv3201a/runtime.hpp"

namespace mitpar::board::cage {

namespace iv = iv3201a;

hal::Status ProcessorBoard::init() {
    if (const hal::Status status = mailbox.init(); status != hal::Status::kOk) {
        return status;
    }
    return iv::install_driver_isr(iv::mailbox::kVector, mailbox, iv::FpuContext::kUntouched);
}

hal::ProcessorPlatform ProcessorBoard::platform(hal::Clock& clock) {
    using hal::BoardId;
    return {clock,
            interrupts,
            mailbox,
            iv::console(),
            iv::to_shared_window(iv::local_dpram_window()),
            {iv::to_shared_window(peer_dpram_window(BoardId::kServo)),
             iv::to_shared_window(peer_dpram_window(BoardId::kForceIo)),
             iv::to_shared_window(peer_dpram_window(BoardId::kLearner))},
            iv::to_shared_window(kMemoryBoardWindow)};
}

bool initialised(const char* board, const char* what, hal::Status status) {
    if (status == hal::Status::kOk) {
        return true;
    }
    iv::BoardConsole& console = iv::console();
    console.write_now(board);
    console.write_now(" board: ");
    console.write_now(what);
    console.write_now(" failed (");
    console.write_now(hal::to_string(status));
    console.write_now(")\n");
    return false;
}

bool initialised(const char* board, const InitResult& result) {
    return result.ok() || initialised(board, result.failed, result.status);
}

}  // namespace mitpar::board::cage

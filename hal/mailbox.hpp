// The mailbox interrupt: a doorbell only. It carries no data, and a lost doorbell must
// not lose any: receivers also poll their rings on their tick (hal/messaging/channel.hpp).
#pragma once

#include "hal/board_id.hpp"
#include "hal/status.hpp"

namespace mitpar::hal {

using DoorbellHandler = void (*)(void* context);

class Mailbox {
  public:
    // Rings the doorbell of another board.
    virtual Status ring(BoardId board) = 0;
    // Called (in interrupt context on the boards) when some board rings ours.
    virtual void on_doorbell(DoorbellHandler handler, void* context) = 0;

  protected:
    ~Mailbox() = default;
};

}  // namespace mitpar::hal

// What every IV-3201A of the cage brings to its image's platform
// (hal::ProcessorPlatform): the CPU's interrupt mask, its mailbox with its interrupt
// entry, its console, its own DPRAM window and every board's over VMEbus, the memory
// board. Board build only: the drivers run on MmioBus.
#pragma once

#include "board/cage/cage_table.hpp"
#include "board/cage/init_result.hpp"
#include "board/common/mmio_bus.hpp"
#include "board/ironics_iv3201a/interrupts.hpp"
#include "board/ironics_iv3201a/location_monitor_mailbox.hpp"
#include "hal/platform.hpp"
#include "hal/status.hpp"
#include "hal/time.hpp"

namespace mitpar::board::cage {

struct ProcessorBoard {
    // The mailbox initialised and its interrupt (integer code only) installed.
    hal::Status init();
    // The bundle with this board's clock; the constructor of a static board may call it
    // (it only takes addresses).
    hal::ProcessorPlatform platform(hal::Clock& clock);

    MmioBus bus;
    iv3201a::CpuInterruptControl interrupts;
    iv3201a::LocationMonitorMailbox<MmioBus> mailbox{bus, mailbox_config()};
};

// kOk: true. Otherwise prints "<board> board: <what> failed (<status>)" on the console
// and returns false.
bool initialised(const char* board, const char* what, hal::Status status);
// A composition's init sequence, likewise: the device that failed is named.
bool initialised(const char* board, const InitResult& result);

// What a hal::board_*_platform returns: the platform with the interrupts let in once its
// board initialised, else null.
template <class Platform>
Platform* platform_or_null(bool board_initialised, Platform& platform) {
    if (!board_initialised) {
        return nullptr;
    }
    iv3201a::open_interrupts();
    return &platform;
}

}  // namespace mitpar::board::cage

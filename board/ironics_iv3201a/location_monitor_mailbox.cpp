// Compiles the mailbox for the board's bus, so the m68k build checks it.
#include "board/ironics_iv3201a/location_monitor_mailbox.hpp"

#include "board/common/mmio_bus.hpp"

namespace mitpar::board::iv3201a {

template class LocationMonitorMailbox<MmioBus>;

}  // namespace mitpar::board::iv3201a

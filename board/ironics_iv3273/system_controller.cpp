// Compiles the driver for the board's bus, so the m68k build checks it.
#include "board/ironics_iv3273/system_controller.hpp"

#include "board/common/mmio_bus.hpp"

namespace mitpar::board::iv3273 {

template class SystemController<MmioBus>;

}  // namespace mitpar::board::iv3273

// Compiles the console for the board's bus, so the m68k build checks it.
#include "board/ironics_iv3201a/duart_console.hpp"

#include "board/common/mmio_bus.hpp"

namespace mitpar::board::iv3201a {

template class DuartConsole<MmioBus>;

}  // namespace mitpar::board::iv3201a

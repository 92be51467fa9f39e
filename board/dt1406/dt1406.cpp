// Compiles the DT1406 driver for the board's bus, so the m68k build checks it.
#include "board/common/mmio_bus.hpp"
#include "board/dt1406/analog_output.hpp"

namespace mitpar::board::dt1406 {

template class Dt1406AnalogOutput<MmioBus>;

}  // namespace mitpar::board::dt1406

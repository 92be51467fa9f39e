// Compiles the DT1401 drivers for the board's bus, so the m68k build checks them.
#include "board/common/mmio_bus.hpp"
#include "board/dt1401/analog_input.hpp"
#include "board/dt1401/analog_output.hpp"
#include "board/dt1401/digital_io.hpp"

namespace mitpar::board::dt1401 {

template class Dt1401AnalogInput<MmioBus>;
template class Dt1401AnalogOutput<MmioBus>;
template class Dt1401DigitalIo<MmioBus>;

}  // namespace mitpar::board::dt1401

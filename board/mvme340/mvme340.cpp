// Compiles the MVME340 drivers for the board's bus, so the m68k build checks them.
#include "board/common/mmio_bus.hpp"
#include "board/mvme340/counter_clock.hpp"
#include "board/mvme340/jr3_port.hpp"
#include "board/mvme340/tick_clock.hpp"
#include "board/mvme340/timer_tick.hpp"

namespace mitpar::board::mvme340 {

template class Mc68230Tick<MmioBus>;
template class Mc68230Jr3Port<MmioBus>;
template class Mc68230CounterClock<MmioBus>;
template class TickClock<MmioBus>;

}  // namespace mitpar::board::mvme340

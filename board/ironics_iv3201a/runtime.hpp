// What the start-up pieces of the IV-3201A image share: the console every layer of the
// runtime prints on, and the entry points written in start.S.
#pragma once

#include "board/common/mmio_bus.hpp"
#include "board/ironics_iv3201a/duart_console.hpp"

namespace mitpar::board::iv3201a {

using BoardConsole = DuartConsole<MmioBus>;
BoardConsole& console();

// Called, with interrupts masked, before an unhandled exception or a fatal stop
// prints and returns to the monitor, and when an image returns: a board sets this to
// reach a safe state (the servo board turns the amplifiers off). It runs once, the
// first of those times; it must not use the FPU.
using SafeStateHook = void (*)();
void set_safe_state_hook(SafeStateHook hook);
void enter_safe_state();

// Prints "*** <what>" on the console and returns to the ROM monitor.
[[noreturn]] void fatal_stop(const char* what);

// After initialisation newlib's heap is sealed: any later allocation fails (ENOMEM)
// and is counted, so "no heap after init" is enforced rather than hoped for.
void seal_heap();
unsigned heap_refusals();

}  // namespace mitpar::board::iv3201a

extern "C" {
[[noreturn]] void board_return_to_monitor();
void board_set_vbr(const void* table);
bool board_fpu_probe();
void board_line_f_during_probe();
void __exception_entry();
extern void (*__vector_table[])();
extern unsigned long __monitor_vbr;
}

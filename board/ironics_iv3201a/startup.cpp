// Board start-up after start.S: vectors, .bss, console, 68881 check, static
// constructors, then the image's firmware_main, then its board's safe state and back
// to the monitor.
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "board/ironics_iv3201a/board_table.hpp"
#include "board/ironics_iv3201a/interrupts.hpp"
#include "board/ironics_iv3201a/runtime.hpp"
#include "hal/boot_info.hpp"

// newlib's integer-only printf: its full printf links dtoa, whose big integers come from
// the heap (sealed by now). Declared here: newlib's stdio.h hides it in strict ISO modes.
extern "C" int iprintf(const char* format, ...) __attribute__((format(printf, 1, 2)));

extern "C" {
extern char __bss_start[], __bss_end[];
extern char __image_start[], __image_end[], __image_budget[];
extern char __ram_base[], __ram_size[], __monitor_size[], __dpram_base[], __dpram_size[];
extern char __stack_bottom[], __stack_top[], __heap_start[], __heap_end[];
extern char __data_start[], __data_end[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
void board_start();
}

namespace mitpar::board::iv3201a {
namespace {

// In .data: set on the first start of a download. A second 'G' of the same download
// would run with stale .data, so it is refused instead.
volatile bool image_has_run = false;

std::uint32_t address_of(const void* symbol) {
    return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(symbol));
}

void install_vector_table() {
    // Keep the monitor's debugging vectors (board_table.hpp) so breakpoints, tracing
    // and TRAP #15 still reach it while an image is brought up.
    auto* monitor_table = reinterpret_cast<void (**)()>(__monitor_vbr);
    for (unsigned vector_number : kMonitorVectors) {
        __vector_table[vector_number] = monitor_table[vector_number];
    }
    board_set_vbr(__vector_table);
}

bool fpu_present() {
    void (*saved)() = __vector_table[vector::kLineF];
    __vector_table[vector::kLineF] = board_line_f_during_probe;
    bool present = board_fpu_probe();
    __vector_table[vector::kLineF] = saved;
    return present;
}

void run_static_constructors() {
    for (auto* constructor = __init_array_start; constructor != __init_array_end; ++constructor) {
        (*constructor)();
    }
}

}  // namespace
}  // namespace mitpar::board::iv3201a

extern "C" void board_start() {
    using namespace mitpar::board::iv3201a;
    console().init();
    if (image_has_run) {
        console().write_now("\n*** this download has already run: load it again before 'G'\n");
        return;
    }
    image_has_run = true;

    std::memset(__bss_start, 0, static_cast<std::size_t>(__bss_end - __bss_start));
    install_vector_table();
    const bool fpu = fpu_present();
    if (!fpu) {
        fatal_stop("no MC68881 answered: this image is built for -m68881");
    }
    run_static_constructors();
    std::setvbuf(stdout, nullptr, _IONBF, 0);  // unbuffered: no stdio buffer from the heap

    const auto image_size = static_cast<std::uint32_t>(__image_end - __image_start);
    const mitpar::hal::MemoryRegion regions[] = {
        {"RAM", address_of(__ram_base), address_of(__ram_size)},
        {"monitor", address_of(__ram_base), address_of(__monitor_size)},
        {"image", address_of(__image_start), image_size},
        {"data", address_of(__data_start), static_cast<std::uint32_t>(__data_end - __data_start)},
        {"bss", address_of(__bss_start), static_cast<std::uint32_t>(__bss_end - __bss_start)},
        {"heap", address_of(__heap_start), static_cast<std::uint32_t>(__heap_end - __heap_start)},
        {"stack", address_of(__stack_bottom),
         static_cast<std::uint32_t>(__stack_top - __stack_bottom)},
        {"DPRAM window", address_of(__dpram_base), address_of(__dpram_size)},
    };
    const mitpar::hal::BootInfo boot{"Ironics IV-3201A", regions,
                                     sizeof regions / sizeof regions[0], fpu};
    seal_heap();
    const int status = firmware_main(boot);
    mitpar::board::iv3201a::CpuInterruptControl().disable();
    enter_safe_state();
    iprintf("image finished (status %d); returning to the monitor\n", status);
}

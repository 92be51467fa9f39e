// Test image: the interrupt entries and the 68881. The background loads FP0-FP7 and a
// rounding mode into the 68881 and spins while the MVME340 tick interrupts it; the
// tick's body does floating point, as the servo's PD law does. Through the FPU entry
// nothing of the background's 68881 state may change and the body must run with FPCR
// 0; through the integer entry (the control) the body's maths show through. Last, a
// breakpoint (TRAP #14, a vector the monitor keeps) goes through the safe state to the
// monitor's handler. The host test (boot_smoke_test.cpp) reads what it prints.
#include <cstdint>
#include <cstdio>

#include "board/cage/cage_table.hpp"
#include "board/common/mmio_bus.hpp"
#include "board/ironics_iv3201a/interrupts.hpp"
#include "board/ironics_iv3201a/runtime.hpp"
#include "board/mvme340/board_table.hpp"
#include "board/mvme340/timer_tick.hpp"
#include "hal/boot_info.hpp"

namespace {

namespace iv = mitpar::board::iv3201a;
namespace pit = mitpar::board::mvme340;

constexpr std::uint32_t kRoundToZero = 0x10;  // FPCR RND = 01
constexpr unsigned kSpinLoops = 100'000;      // ~50 ms of a 68020: ~50 ticks

volatile unsigned ticks = 0;
volatile bool fpcr_clean = true;
volatile double accumulator = 1.0;

void tick_body(void*) {
    std::uint32_t fpcr = 0;
    asm volatile("fmove.l %%fpcr, %0" : "=d"(fpcr));
    if (fpcr != 0) {
        fpcr_clean = false;
    }
    accumulator = accumulator * 1.000001 + 0.5;  // compiled 68881 code: FP0 and FP1
    ticks = ticks + 1;
}

// Loads FP0-FP7 with 1..8 and FPCR with round-toward-zero, spins, and returns how many
// of the nine no longer hold what was loaded.
unsigned background_changes() {
    unsigned changed = 0;
    unsigned loops = kSpinLoops;
    asm volatile(
        "moveq %[round], %%d0\n\t"
        "fmove.l %%d0, %%fpcr\n\t"
        "moveq #1, %%d0\n\tfmove.l %%d0, %%fp0\n\t"
        "moveq #2, %%d0\n\tfmove.l %%d0, %%fp1\n\t"
        "moveq #3, %%d0\n\tfmove.l %%d0, %%fp2\n\t"
        "moveq #4, %%d0\n\tfmove.l %%d0, %%fp3\n\t"
        "moveq #5, %%d0\n\tfmove.l %%d0, %%fp4\n\t"
        "moveq #6, %%d0\n\tfmove.l %%d0, %%fp5\n\t"
        "moveq #7, %%d0\n\tfmove.l %%d0, %%fp6\n\t"
        "moveq #8, %%d0\n\tfmove.l %%d0, %%fp7\n\t"
        "1: subq.l #1, %1\n\t"
        "bne.s 1b\n\t"
        "moveq #0, %0\n\t"
        "fmove.l %%fpcr, %%d0\n\t"
        "cmp.l %[round], %%d0\n\tbeq.s 2f\n\taddq.l #1, %0\n"
        "2: fcmp.l #1, %%fp0\n\tfbeq 3f\n\taddq.l #1, %0\n"
        "3: fcmp.l #2, %%fp1\n\tfbeq 3f\n\taddq.l #1, %0\n"
        "3: fcmp.l #3, %%fp2\n\tfbeq 3f\n\taddq.l #1, %0\n"
        "3: fcmp.l #4, %%fp3\n\tfbeq 3f\n\taddq.l #1, %0\n"
        "3: fcmp.l #5, %%fp4\n\tfbeq 3f\n\taddq.l #1, %0\n"
        "3: fcmp.l #6, %%fp5\n\tfbeq 3f\n\taddq.l #1, %0\n"
        "3: fcmp.l #7, %%fp6\n\tfbeq 3f\n\taddq.l #1, %0\n"
        "3: fcmp.l #8, %%fp7\n\tfbeq 3f\n\taddq.l #1, %0\n"
        "3: moveq #0, %%d0\n\t"
        "fmove.l %%d0, %%fpcr"
        : "=&d"(changed), "+d"(loops)
        : [round] "i"(kRoundToZero)
        : "d0", "fp0", "fp1", "fp2", "fp3", "fp4", "fp5", "fp6", "fp7", "cc", "memory");
    return changed;
}

void run_phase(const char* name, pit::Mc68230Tick<mitpar::board::MmioBus>& tick,
               iv::FpuContext fpu) {
    iv::CpuInterruptControl interrupts;
    interrupts.disable();
    ticks = 0;
    fpcr_clean = true;
    iv::install_driver_isr(pit::kTickVector, tick, fpu);
    tick.start(1000, &tick_body, nullptr);
    iv::open_interrupts();
    const unsigned changed = background_changes();
    interrupts.disable();
    tick.stop();
    std::printf("%s: %u ticks, %u of 9 68881 registers changed, FPCR in the ISR %s\n", name, ticks,
                changed, fpcr_clean ? "0" : "not 0");
}

void report_safe_state() {
    iv::console().write_now("safe state reached\n");
}

}  // namespace

int firmware_main(const mitpar::hal::BootInfo&) {
    mitpar::board::MmioBus bus;
    pit::Mc68230Tick<mitpar::board::MmioBus> tick(bus, mitpar::board::cage::kServoTickConfig);
    run_phase("saved", tick, iv::FpuContext::kSaved);
    run_phase("untouched", tick, iv::FpuContext::kUntouched);

    iv::set_safe_state_hook(&report_safe_state);
    iv::chain_monitor_vectors_through_safe_state();
    std::printf("breakpoint\n");
    asm volatile("trap #14");
    std::printf("back from the monitor\n");
    return 0;
}

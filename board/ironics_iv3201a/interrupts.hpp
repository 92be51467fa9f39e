// Interrupts on an IV-3201A image: a C++ body per vector behind one of two assembly
// entries (isr_entry.S), the CPU's interrupt mask as a hal::InterruptControl, and the
// monitor's vectors chained through the image's safe state.
//
// Both entries save d0-d1/a0-a1 (what a C++ function may clobber; it keeps the other
// integer registers itself), find the vector's slot from the format/vector word the
// CPU stacked and call body(context). FpuContext::kSaved adds the 68881: FSAVE; unless
// the frame is null, FMOVEM.X FP0-FP1 (the ABI's call-clobbered FP registers; the body
// keeps FP2-FP7 as it keeps d2-d7/a2-a6) and FMOVEM.L FPCR/FPSR/FPIAR; the body runs
// with FPCR 0 (round to nearest, no exception traps); on the way out the same in
// reverse, FRESTORE last.
#pragma once

#include <cstdint>

#include "hal/interrupts.hpp"
#include "hal/status.hpp"

namespace mitpar::board::iv3201a {

using IsrBody = void (*)(void* context);

enum class FpuContext : std::uint8_t {
    kUntouched,  // the body is integer code only: the 68881 is not saved
    kSaved,      // the body may use the 68881: the entry saves and restores its context
};

// Points `vector` of the image's table at an entry that calls body(context).
// kInvalidArgument for a null body or a vector that is not an interrupt's (the
// autovectors 25-31 and the user vectors 64-255 are).
hal::Status install_isr(unsigned vector, IsrBody body, void* context, FpuContext fpu);

// A driver whose handle_interrupt() is its interrupt service, as the vector's body.
template <class Driver>
hal::Status install_driver_isr(unsigned vector, Driver& driver, FpuContext fpu) {
    return install_isr(
        vector, [](void* d) { static_cast<Driver*>(d)->handle_interrupt(); }, &driver, fpu);
}

// The monitor's debugging vectors (bus error, trace, breakpoint; board_table.hpp
// kMonitorVectors less TRAP #15, the system calls) through the safe state first: each
// runs the safe-state hook (runtime.hpp), then the monitor's handler with the CPU's
// frame as it was. For a board whose stopped loop must not leave an output driven.
void chain_monitor_vectors_through_safe_state();

// The status register's mask (IPL, bits 10-8). disable() raises it to 7 (level 7, the
// abort switch, is not maskable) and returns the previous SR; restore() puts the IPL
// back and leaves the other SR bits alone.
class CpuInterruptControl final : public hal::InterruptControl {
  public:
    std::uint32_t disable() override;
    void restore(std::uint32_t previous) override;
};

// IPL 0: every installed interrupt may come in. Start-up runs the image masked.
void open_interrupts();

}  // namespace mitpar::board::iv3201a

#include "host_sim/emulated/call_timing.hpp"

#include <unicorn/unicorn.h>

namespace mitpar::emulated {

CallTiming::CallTiming(EmulatedCpu& cpu, std::uint32_t entry) : cpu_(cpu) {
    cpu_.watch(entry, [this](EmulatedCpu& c) { entered(c); });
}

void CallTiming::entered(EmulatedCpu& cpu) {
    if (open_) {
        ++unpaired_;
    }
    const std::uint32_t sp = cpu.reg(UC_M68K_REG_A7);
    const std::uint32_t return_address = cpu.read_long(sp);
    if (return_addresses_.insert(return_address).second) {
        cpu_.watch(return_address, [this](EmulatedCpu& c) { returned(c); });
    }
    open_ = true;
    stack_after_return_ = sp + 4;
    const CpuStats& stats = cpu.stats();
    clocks_ = stats.cycles;
    instructions_ = stats.instructions;
}

void CallTiming::returned(EmulatedCpu& cpu) {
    if (!open_ || cpu.reg(UC_M68K_REG_A7) != stack_after_return_) {
        return;  // the caller's code reached by another path
    }
    open_ = false;
    const CpuStats& stats = cpu.stats();
    calls_.add(stats.cycles - clocks_, stats.instructions - instructions_);
}

}  // namespace mitpar::emulated

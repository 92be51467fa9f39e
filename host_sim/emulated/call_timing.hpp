// Times the calls of one function of a running image, entry to return, as a logic
// analyser triggered on its address would: a watch on its first instruction notes the
// clocks, the instructions and the return address on the stack; a watch on each return
// address (added the first time its call site calls) closes the call when the stack
// pointer is back where the call left it. The clocks run from the start of the block at
// its entry to the start of the block at its return, both charged as they start. An
// interrupt taken inside a call is in its time, as on the board. One call open at a time: the
// functions timed so are not recursive (a nested entry is counted as unpaired and not timed).
#pragma once

#include <cstdint>
#include <set>

#include "host_sim/emulated/clock_figures.hpp"
#include "host_sim/emulated/emulated_cpu.hpp"

namespace mitpar::emulated {

class CallTiming {
  public:
    // Watches the function whose first instruction is at `entry`. The CPU must outlive it.
    CallTiming(EmulatedCpu& cpu, std::uint32_t entry);
    CallTiming(const CallTiming&) = delete;
    CallTiming& operator=(const CallTiming&) = delete;

    const ClockFigures& calls() const { return calls_; }
    std::uint64_t unpaired() const { return unpaired_; }

  private:
    void entered(EmulatedCpu& cpu);
    void returned(EmulatedCpu& cpu);

    EmulatedCpu& cpu_;
    std::set<std::uint32_t> return_addresses_;
    bool open_ = false;
    std::uint32_t stack_after_return_ = 0;
    std::uint64_t clocks_ = 0;
    std::uint64_t instructions_ = 0;
    ClockFigures calls_;
    std::uint64_t unpaired_ = 0;
};

}  // namespace mitpar::emulated

#include "host_sim/emulated/interrupt_timing.hpp"

#include <algorithm>

namespace mitpar::emulated {

void InterruptTiming::request_raised(unsigned level, std::uint64_t cycles) {
    if (level < kLevels && !raised_[level]) {
        raised_[level] = true;
        raised_at_[level] = cycles;
    }
}

void InterruptTiming::request_lowered(unsigned level) {
    if (level < kLevels) {
        raised_[level] = false;
    }
}

void InterruptTiming::entered(unsigned vector, unsigned level, Clocks clocks,
                              std::uint64_t instructions) {
    if (level != 0 && level < kLevels && raised_[level]) {
        max_latency_ = std::max(max_latency_, clocks.cache - raised_at_[level]);
        raised_[level] = false;  // the acknowledge takes this request
    }
    ++entries_[vector % kVectors];
    if (depth_ == kMaxNesting) {
        ++overflows_;
        ++overflow_depth_;
    } else {
        open_[depth_++] = {vector % kVectors, clocks, instructions};
    }
    max_depth_ = std::max(max_depth_, depth_ + overflow_depth_);
}

void InterruptTiming::returned(Clocks clocks, std::uint64_t instructions) {
    if (overflow_depth_ != 0) {
        --overflow_depth_;
        return;
    }
    if (depth_ == 0) {
        ++unmatched_returns_;
        return;
    }
    const Open& open = open_[--depth_];
    Handler& h = handlers_[open.vector];
    const std::uint64_t spent = clocks.cache - open.clocks.cache;
    const std::uint64_t spent_worst = clocks.worst - open.clocks.worst;
    const std::uint64_t ran = instructions - open.instructions;
    ++h.runs;
    h.cycles += spent;
    h.max_cycles = std::max(h.max_cycles, spent);
    h.worst_case_cycles += spent_worst;
    h.max_worst_case_cycles = std::max(h.max_worst_case_cycles, spent_worst);
    h.instructions += ran;
    h.max_instructions = std::max(h.max_instructions, ran);
}

}  // namespace mitpar::emulated

// What an embedded engineer asks of a board's interrupts before trusting it, as one
// emulated CPU measures them: per vector, how often its handler ran and its clocks and
// instructions from entry to its RTE (mean, max; a handler interrupted by another
// includes it), how deep handlers nested, and the worst latency from a request to its
// handler's entry. Clocks are the CPU's own (16 MHz on the IV-3201A), block-granular as
// the emulated CPU charges them: the cache case its time runs on, and beside it the same
// instructions at the manual's worst case (cycles.hpp).
#pragma once

#include <array>
#include <cstdint>

namespace mitpar::emulated {

class InterruptTiming {
  public:
    static constexpr unsigned kVectors = 256;
    static constexpr unsigned kLevels = 8;      // 0: not an interrupt
    static constexpr unsigned kMaxNesting = 8;  // deeper entries are counted, not timed

    // A CPU's clock count at both cases.
    struct Clocks {
        std::uint64_t cache = 0;
        std::uint64_t worst = 0;
    };

    struct Handler {
        std::uint64_t runs = 0;
        std::uint64_t cycles = 0;  // total, entry to RTE (cache case)
        std::uint64_t max_cycles = 0;
        std::uint64_t worst_case_cycles = 0;  // total at the worst case
        std::uint64_t max_worst_case_cycles = 0;
        std::uint64_t instructions = 0;
        std::uint64_t max_instructions = 0;
    };

    // A request at `level` is up (first seen at `cycles`), or down again.
    void request_raised(unsigned level, std::uint64_t cycles);  // cache-case clocks
    void request_lowered(unsigned level);
    // Entry into the handler of `vector`; level 0 for an exception (a trap, a fault).
    void entered(unsigned vector, unsigned level, Clocks clocks, std::uint64_t instructions);
    void returned(Clocks clocks, std::uint64_t instructions);

    const Handler& handler(unsigned vector) const { return handlers_[vector % kVectors]; }
    // Entries into the vector's handler, the one under way included (Handler::runs counts
    // those that returned).
    std::uint64_t entries(unsigned vector) const { return entries_[vector % kVectors]; }
    unsigned max_depth() const { return max_depth_; }
    std::uint64_t max_latency_cycles() const { return max_latency_; }
    // Entries past kMaxNesting, and RTEs with no entry to match (an image's own frame).
    std::uint64_t overflows() const { return overflows_; }
    std::uint64_t unmatched_returns() const { return unmatched_returns_; }

  private:
    struct Open {
        unsigned vector;
        Clocks clocks;
        std::uint64_t instructions;
    };

    std::array<Handler, kVectors> handlers_{};
    std::array<std::uint64_t, kVectors> entries_{};
    std::array<Open, kMaxNesting> open_{};
    unsigned depth_ = 0;
    unsigned overflow_depth_ = 0;  // entries beyond kMaxNesting still open
    unsigned max_depth_ = 0;
    std::array<std::uint64_t, kLevels> raised_at_{};
    std::array<bool, kLevels> raised_{};
    std::uint64_t max_latency_ = 0;
    std::uint64_t overflows_ = 0;
    std::uint64_t unmatched_returns_ = 0;
};

}  // namespace mitpar::emulated

// Port interrupt -> background loop. The MVME340 handshake latch holds one word, so the
// interrupt takes every waiting word into a ring and does nothing else: integer moves
// only, no 68881, hence no FPU context save in the ISR. The background loop drains the
// ring into the ForceIoService, a bounded number of words per pass.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

#include "firmware/force_io/force_io_service.hpp"
#include "hal/parallel_port.hpp"
#include "hal/status.hpp"
#include "hal/time.hpp"

namespace mitpar::firmware::force_io {

// Single producer (the ISR) writes head_, single consumer (the loop) writes tail_.
template <std::size_t Capacity>
class WordRing {
    static_assert(Capacity > 0 && (Capacity & (Capacity - 1)) == 0, "power of two");

  public:
    // False (and one overrun counted) when full: the word is dropped, the decoder will
    // see the gap.
    bool push(std::uint16_t word) {
        const std::uint32_t head = head_.load(std::memory_order_relaxed);
        if (head - tail_.load(std::memory_order_acquire) >= Capacity) {
            overruns_.store(overruns_.load(std::memory_order_relaxed) + 1,
                            std::memory_order_relaxed);
            return false;
        }
        words_[head % Capacity] = word;
        head_.store(head + 1, std::memory_order_release);
        return true;
    }

    bool pop(std::uint16_t& word) {
        return pop_up_to(1, [&word](std::uint16_t taken) { word = taken; }) == 1;
    }

    // Up to max_words of the words waiting, oldest first, to take(word): one look at head
    // and one store of tail for the lot. Returns how many were taken; words the producer
    // adds meanwhile wait for the next call.
    template <typename Take>
    std::size_t pop_up_to(std::size_t max_words, Take&& take) {
        const std::uint32_t tail = tail_.load(std::memory_order_relaxed);
        const std::uint32_t waiting = head_.load(std::memory_order_acquire) - tail;
        const std::uint32_t count =
            waiting < max_words ? waiting : static_cast<std::uint32_t>(max_words);
        for (std::uint32_t i = 0; i < count; ++i) {
            take(words_[(tail + i) % Capacity]);
        }
        tail_.store(tail + count, std::memory_order_release);
        return count;
    }

    std::uint32_t overruns() const { return overruns_.load(std::memory_order_relaxed); }

  private:
    std::array<std::uint16_t, Capacity> words_{};
    std::atomic<std::uint32_t> head_{0};
    std::atomic<std::uint32_t> tail_{0};
    std::atomic<std::uint32_t> overruns_{0};
};

// 256 words: 32 scans, 32 ms at 1000 samples/s of background-loop latency.
inline constexpr std::size_t kCaptureWords = 256;

class Jr3PortCapture {
  public:
    explicit Jr3PortCapture(hal::ParallelInput& port) : port_(port) {}

    hal::Status attach() { return port_.on_word(&Jr3PortCapture::on_word, this); }

    // The interrupt handler (also usable from a polling loop).
    static void on_word(void* context);

    // Background: up to max_words words into the service, then its liveness check; the
    // steps merged into one result.
    StepResult drain(ForceIoService& service, hal::Microseconds now, std::size_t max_words);

    std::uint32_t overruns() const { return ring_.overruns(); }

  private:
    hal::ParallelInput& port_;
    WordRing<kCaptureWords> ring_{};
};

}  // namespace mitpar::firmware::force_io

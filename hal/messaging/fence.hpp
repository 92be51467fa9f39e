// Ordering between the stores that fill a message and the store that publishes it.
// Shared words are volatile, so the compiler keeps their program order; the 68020 and
// VMEbus complete accesses in order, so on the boards nothing more is needed. A host
// running images on threads of a weakly ordered CPU also needs the hardware fence.
#pragma once

namespace mitpar::hal::messaging {

// Before the store that publishes (ring head, even topic generation).
inline void publish_fence() {
#if defined(__m68k__)
    asm volatile("" ::: "memory");
#else
    __atomic_thread_fence(__ATOMIC_RELEASE);
#endif
}

// After the load that says data is there, before reading that data.
inline void consume_fence() {
#if defined(__m68k__)
    asm volatile("" ::: "memory");
#else
    __atomic_thread_fence(__ATOMIC_ACQUIRE);
#endif
}

}  // namespace mitpar::hal::messaging

#include "board/ironics_iv3201a/interrupts.hpp"

#include "board/ironics_iv3201a/board_table.hpp"
#include "board/ironics_iv3201a/runtime.hpp"

namespace {

struct IsrSlot {
    mitpar::board::iv3201a::IsrBody body;
    void* context;
};
static_assert(sizeof(IsrSlot) == 8, "isr_entry.S indexes the slots by 2 x the vector offset");

}  // namespace

extern "C" {
// Read by isr_entry.S: the slot of vector n is at 8 n.
IsrSlot board_isr_table[mitpar::board::iv3201a::vector::kCount];
void board_isr_entry();
void board_isr_entry_fpu();
void board_safe_state_then_monitor();

// For isr_entry.S, which calls it with every interrupt masked.
void board_enter_safe_state() {
    mitpar::board::iv3201a::enter_safe_state();
}
}

namespace mitpar::board::iv3201a {

namespace {

constexpr unsigned kFirstUserVector = 64;

bool interrupt_vector(unsigned number) {
    return (number > vector::kAutovectorBase && number < vector::kTrapBase) ||
           (number >= kFirstUserVector && number < vector::kCount);
}

constexpr std::uint16_t kIplMask = 0x0700;

}  // namespace

hal::Status install_isr(unsigned number, IsrBody body, void* context, FpuContext fpu) {
    if (body == nullptr || !interrupt_vector(number)) {
        return hal::Status::kInvalidArgument;
    }
    // The slot before the vector: until the vector points at an entry, the old handler
    // takes the interrupt.
    board_isr_table[number] = {body, context};
    __vector_table[number] = fpu == FpuContext::kSaved ? board_isr_entry_fpu : board_isr_entry;
    return hal::Status::kOk;
}

void chain_monitor_vectors_through_safe_state() {
    for (const unsigned number : kMonitorVectors) {
        if (number != vector::kTrap15) {
            __vector_table[number] = board_safe_state_then_monitor;
        }
    }
}

std::uint32_t CpuInterruptControl::disable() {
    std::uint16_t sr = 0;
    asm volatile(
        "move.w %%sr, %0\n\t"
        "ori.w  #0x0700, %%sr"
        : "=d"(sr)
        :
        : "memory", "cc");
    return sr;
}

void CpuInterruptControl::restore(std::uint32_t previous) {
    std::uint16_t sr = 0;
    asm volatile("move.w %%sr, %0" : "=d"(sr) : : "memory");
    sr = static_cast<std::uint16_t>((sr & ~kIplMask) | (previous & kIplMask));
    asm volatile("move.w %0, %%sr" : : "d"(sr) : "memory", "cc");
}

void open_interrupts() {
    asm volatile("andi.w #0xF8FF, %%sr" : : : "memory", "cc");
}

}  // namespace mitpar::board::iv3201a

// Test image: proves static constructors, <cmath> and float printf on the 68881 through newlib,
// then runs an ILLEGAL instruction whose address it prints first, so the host test can check that
// the default handler reports vector 4 at exactly that PC.
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "hal/boot_info.hpp"

namespace {

// Set by a static constructor, which start-up runs through .init_array before
// firmware_main (constructors do no I/O: the console is printed to later).
// The volatile read keeps the compiler from folding this into static initialisation.
volatile int six = 6;
struct ConstructedAtStartUp {
    ConstructedAtStartUp() : value(six * 7) {}
    volatile int value;
};
ConstructedAtStartUp constructed_at_start_up;

}  // namespace

int firmware_main(const mitpar::hal::BootInfo& boot) {
    std::printf("boot_check on %s, 68881 %s\n", boot.board_name,
                boot.fpu_present ? "present" : "absent");
    std::printf("static constructor ran: %d\n", constructed_at_start_up.value);
    volatile double two = 2.0;
    std::printf("sqrt(2) = %.6f\n", std::sqrt(two));
    std::printf("size_t %zu\n", sizeof(std::size_t));

    std::uint32_t illegal_at = 0;
    asm volatile(
        "lea 1f, %%a0\n\t"
        "move.l %%a0, %0\n\t"
        : "=m"(illegal_at)
        :
        : "a0");
    std::printf("illegal instruction at 0x%08lX\n", static_cast<unsigned long>(illegal_at));
    asm volatile("1: illegal");
    std::printf("not reached\n");
    return 1;
}
